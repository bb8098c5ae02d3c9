#version 330 core
// Dominant region or pitch control (docs/pitch-control.md) at each texel centre of a
// field-resolution grid: row j is y = origin.y + (j + 0.5) * cell.y (y down, rcssserver). Every
// player's reach time (turn, accelerate, run), the best per side, then the signed margin
// t_right - t_left (dominance, cycles) or P(attacking controls) = logistic((t_def - t_att) / scale),
// into an R32F target, and its colour over the grass (render::control_colour) into an RGBA8 one,
// opaque, which the host stretches over the pitch with linear filtering (one copy, no per-pixel
// pass at the screen's size); the boundary is a polyline marched on the values (pitch_control_layer).
// llvmpipe runs both sides of every branch, so the code is straight-line: selects, no early outs.
uniform vec2 u_origin;   // field point of texel (0, 0)'s corner
uniform vec2 u_cell;     // metres per texel
// 22 slots always, so the loop unrolls and every index is a constant; the slots of players not on
// the pitch hold a runner 10 km away, who arrives after u_never and so changes nothing.
uniform vec4 u_motion[22];  // position.xy, velocity.xy (m/cycle)
uniform vec4 u_body[22];    // cos(body), sin(body), reach, side (+1 left, -1 right)
uniform vec4 u_run[22];     // accel, run speed, log2(decay), degrees per radian / turn rate
uniform vec4 u_inverse[22]; // 1 / accel, 1 / run speed, reach^2, unused
uniform int u_pitch_control;  // 1: P(attacking controls); 0: the dominance margin
uniform float u_attacking;    // +1: the left side attacks, -1: the right side
uniform float u_scale;        // the logistic's scale, cycles
uniform float u_never;        // a side with nobody on the pitch arrives then
uniform float u_level;        // the boundary: 0 (margin) or 0.5 (P)
uniform float u_gain;         // colour: mix(near, far, clamp(|v - level| * gain, 0, 1))
uniform vec3 u_near_above, u_far_above;  // v > level
uniform vec3 u_near_below, u_far_below;
layout(location = 0) out float o_value;
layout(location = 1) out vec4 o_colour;

float reach_time(int i, vec2 q) {
  vec4 m = u_motion[i], b = u_body[i], k = u_run[i], inv = u_inverse[i];
  vec2 to = q - m.xy;
  float d2 = dot(to, to);
  float d = sqrt(d2);
  float reach = b.z;
  // The angle off the body less the free asin(reach / d), as one atan of the difference (reach_time.cpp).
  float sin_off = abs(b.x * to.y - b.y * to.x), cos_off = dot(b.xy, to);
  float cos_free = sqrt(max(0.0, d2 - inv.z));
  float turn = max(0.0, atan(sin_off * cos_free - cos_off * reach, cos_off * cos_free + sin_off * reach)) * k.w;
  float along = clamp(dot(m.zw, to) / max(d, 1e-6), 0.0, k.y);
  float u0 = along * exp2(turn * k.z);  // along * decay^turn
  float s = d - reach;
  float accel_time = (k.y - u0) * inv.x;
  float accel_distance = 0.5 * (u0 + k.y) * accel_time;
  float accelerating = (sqrt(u0 * u0 + 2.0 * k.x * s) - u0) * inv.x;
  float running = accel_time + (s - accel_distance) * inv.y;
  return d2 <= inv.z ? 0.0 : turn + (s <= accel_distance ? accelerating : running);
}

void main() {
  vec2 q = u_origin + (floor(gl_FragCoord.xy) + 0.5) * u_cell;
  float t_left = u_never, t_right = u_never;
  for (int i = 0; i < 22; ++i) {
    float t = reach_time(i, q);
    bool left = u_body[i].w > 0.0;
    t_left = min(t_left, left ? t : u_never);
    t_right = min(t_right, left ? u_never : t);
  }
  float margin = t_right - t_left;
  float v = u_pitch_control != 0 ? 1.0 / (1.0 + exp(-(u_attacking * margin) / u_scale)) : margin;
  o_value = v;
  float x = v - u_level;
  float t = clamp(abs(x) * u_gain, 0.0, 1.0);
  vec3 colour = x > 0.0 ? mix(u_near_above, u_far_above, t) : mix(u_near_below, u_far_below, t);
  o_colour = vec4(colour, 1.0);
}
