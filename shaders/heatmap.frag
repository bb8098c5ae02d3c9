#version 330 core
// Shooting_Success (model-spec "The functions", the paper's Model 1) at each texel centre of
// a field-resolution grid: row j is y = origin.y + (j + 0.5) * cell.y (y down, rcssserver).
// Output: S in [0, 1] into an R32F target.
uniform vec2 u_origin;        // field point of texel (0, 0)'s corner
uniform vec2 u_cell;          // metres per texel
uniform float u_goal_x;       // the attacked goal line
uniform vec2 u_post1;
uniform vec2 u_post2;
uniform float u_d_unit;
uniform float u_f;
uniform float u_f_max;
uniform float u_press_radius;
uniform int u_count_triangle; // xi rule 1: opponents strictly inside (point, post1, post2)
uniform int u_count_press;    // xi rule 2: other opponents strictly closer than press_radius
uniform int u_opponent_count;
uniform vec2 u_opponents[11];
out float o_success;

const float kPi = 3.14159265358979;

float cross2(vec2 a, vec2 b) { return a.x * b.y - a.y * b.x; }

bool strictly_inside(vec2 p, vec2 a, vec2 b, vec2 c) {
  float d1 = cross2(b - a, p - a);
  float d2 = cross2(c - b, p - b);
  float d3 = cross2(a - c, p - c);
  return (d1 > 0.0 && d2 > 0.0 && d3 > 0.0) || (d1 < 0.0 && d2 < 0.0 && d3 < 0.0);
}

void main() {
  vec2 p = u_origin + (floor(gl_FragCoord.xy) + 0.5) * u_cell;
  float d = abs(u_goal_x - p.x) / u_d_unit;
  vec2 a = u_post1 - p;
  vec2 b = u_post2 - p;
  float alpha = 0.0;  // formula (2); 0 by definition exactly at a post
  if (dot(a, a) > 0.0 && dot(b, b) > 0.0) alpha = atan(abs(cross2(a, b)), dot(a, b));
  int xi = 0;
  for (int i = 0; i < u_opponent_count; ++i) {
    vec2 o = u_opponents[i];
    bool in_triangle = strictly_inside(o, p, u_post1, u_post2);
    if (u_count_triangle != 0 && in_triangle) {
      xi += 1;
    } else if (u_count_press != 0 && dot(o - p, o - p) < u_press_radius * u_press_radius) {
      xi += 1;
    }
  }
  float A = alpha / (kPi * (1.0 + d) * (1.0 + d));
  float B = u_f * alpha / (u_f_max * (1.0 + d) * kPi);
  o_success = (A + B * (1.0 - A)) / (1.0 + float(xi));
}
