#version 330 core
// Shooting_Success (model-spec "The functions", the paper's Model 1), or Defensive (Model 2),
// at each texel centre of a field-resolution grid: row j is y = origin.y + (j + 0.5) * cell.y
// (y down, rcssserver). Writes the value into an R32F target and, in the same pass, its
// colour (colormap.glsl) into an RGBA8 target: one pass, no second read of the values.
uniform vec2 u_origin;        // field point of texel (0, 0)'s corner
uniform vec2 u_cell;          // metres per texel
uniform float u_goal_x;       // the attacked goal line (Defensive: the side's own goal)
uniform vec2 u_post1;
uniform vec2 u_post2;
uniform float u_d_unit;
uniform float u_f;
uniform float u_f_max;
uniform float u_press_radius;
uniform int u_defensive;      // 1: Defensive, formula (3); 0: Shooting_Success, formula (1)
uniform int u_count_triangle; // xi rule 1: opponents strictly inside (point, post1, post2)
uniform int u_count_press;    // xi rule 2: other opponents strictly closer than press_radius
uniform int u_opponent_count;
// x, y and the sign (+1, -1, 0) of cross(post2 - post1, o - post1): the triangle edge that
// does not depend on the texel, computed once per opponent on the CPU.
uniform vec3 u_opponents[11];
uniform int u_log_scale;      // 1: log10 from u_log_min to 0; 0: linear from 0 to 1
uniform float u_log_min;
uniform float u_opacity;
layout(location = 0) out float o_value;
layout(location = 1) out vec4 o_colour;

const float kPi = 3.14159265358979;

float cross2(vec2 a, vec2 b) { return a.x * b.y - a.y * b.x; }

vec3 viridis(float t);  // colormap.glsl

void main() {
  vec2 p = u_origin + (floor(gl_FragCoord.xy) + 0.5) * u_cell;
  float d = abs(u_goal_x - p.x) / u_d_unit;
  vec2 a = u_post1 - p;
  vec2 b = u_post2 - p;
  float alpha = 0.0;  // formula (2); 0 by definition exactly at a post
  if (dot(a, a) > 0.0 && dot(b, b) > 0.0) alpha = atan(abs(cross2(a, b)), dot(a, b));
  float A = alpha / (kPi * (1.0 + d) * (1.0 + d));
  float value = A;
  if (u_defensive == 0) {
    int xi = 0;
    for (int i = 0; i < u_opponent_count; ++i) {
      vec2 o = u_opponents[i].xy;
      float s = u_opponents[i].z;
      // Strictly inside (p, post1, post2): the three edge cross products share one strict sign.
      bool in_triangle = s != 0.0 && cross2(u_post1 - p, o - p) * s > 0.0 &&
                         cross2(p - u_post2, o - u_post2) * s > 0.0;
      if (u_count_triangle != 0 && in_triangle) {
        xi += 1;
      } else if (u_count_press != 0 && dot(o - p, o - p) < u_press_radius * u_press_radius) {
        xi += 1;
      }
    }
    float B = u_f * alpha / (u_f_max * (1.0 + d) * kPi);
    value = (A + B * (1.0 - A)) / (1.0 + float(xi));
  }
  o_value = value;
  float t = u_log_scale != 0 ? (log(max(value, 1e-12)) / log(10.0) - u_log_min) / -u_log_min : value;
  o_colour = vec4(clamp(viridis(clamp(t, 0.0, 1.0)), 0.0, 1.0), u_opacity);
}
