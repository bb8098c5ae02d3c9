#version 330 core
// Dominant region or pitch control (docs/pitch-control.md) at each texel centre of a
// field-resolution grid: row j is y = origin.y + (j + 0.5) * cell.y (y down, rcssserver). Every
// player's reach time (turn, accelerate, run), the best per side, then the signed margin
// t_right - t_left (dominance, cycles) or P(attacking controls) = logistic((t_def - t_att) / scale).
// Writes the value into an R32F target and its colour into an RGBA8 target in the same pass.
uniform vec2 u_origin;   // field point of texel (0, 0)'s corner
uniform vec2 u_cell;     // metres per texel
uniform int u_count;     // players on the pitch, at most 22
uniform vec4 u_motion[22];  // position.xy, velocity.xy (m/cycle)
uniform vec4 u_body[22];    // cos(body), sin(body), reach, side (+1 left, -1 right)
uniform vec4 u_run[22];     // accel, run speed, decay, turn rate (degrees per cycle)
uniform int u_pitch_control;  // 1: P(attacking controls); 0: the dominance margin
uniform float u_attacking;    // +1: the left side attacks, -1: the right side
uniform float u_scale;        // the logistic's scale, cycles
uniform float u_never;        // a side with nobody on the pitch arrives then
uniform vec3 u_left_colour;
uniform vec3 u_right_colour;
uniform float u_opacity;
layout(location = 0) out float o_value;
layout(location = 1) out vec4 o_colour;

const float kDegPerRad = 57.29577951308232;

vec3 diverging(float p);  // pitch_control_colours.glsl

float reach_time(int i, vec2 q) {
  vec2 to = q - u_motion[i].xy;
  float d = length(to);
  float reach = u_body[i].z;
  if (d <= reach) return 0.0;
  // The angle off the body less the free asin(reach / d), as one atan of the difference (reach_time.cpp).
  vec2 body = u_body[i].xy;
  float sin_off = abs(body.x * to.y - body.y * to.x), cos_off = dot(body, to);
  float cos_free = sqrt(max(0.0, d * d - reach * reach));
  float turn_deg = max(0.0, atan(sin_off * cos_free - cos_off * reach, cos_off * cos_free + sin_off * reach) * kDegPerRad);
  vec4 run = u_run[i];  // accel, speed, decay, turn rate
  float turn = run.w > 1e-9 ? turn_deg / run.w : 0.0;
  float along = clamp(dot(u_motion[i].zw, to) / d, 0.0, run.y);
  float u0 = turn > 0.0 ? along * pow(run.z, turn) : along;
  float s = d - reach;
  float accel_time = (run.y - u0) / run.x;
  float accel_distance = 0.5 * (u0 + run.y) * accel_time;
  if (s <= accel_distance) return turn + (sqrt(u0 * u0 + 2.0 * run.x * s) - u0) / run.x;
  return turn + accel_time + (s - accel_distance) / run.y;
}

void main() {
  vec2 q = u_origin + (floor(gl_FragCoord.xy) + 0.5) * u_cell;
  float t_left = u_never, t_right = u_never;
  for (int i = 0; i < u_count; ++i) {
    float t = reach_time(i, q);
    if (u_body[i].w > 0.0) t_left = min(t_left, t); else t_right = min(t_right, t);
  }
  float margin = t_right - t_left;
  if (u_pitch_control != 0) {
    float p = 1.0 / (1.0 + exp(-(u_attacking * margin) / u_scale));
    o_value = p;
    o_colour = vec4(diverging(p), u_opacity);
  } else {
    o_value = margin;
    float strength = margin == 0.0 ? 0.0 : 0.35 + 0.65 * min(1.0, abs(margin) / 10.0);
    o_colour = vec4(margin > 0.0 ? u_left_colour : u_right_colour, u_opacity * strength);
  }
}
