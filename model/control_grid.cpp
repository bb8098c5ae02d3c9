#include "model/control_grid.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "model/float_math.h"

namespace model {
namespace {

// A runner in the form the inner loop reads: what reach_time derives per call, worked out once.
struct FloatRunner {
  float x, y, vx, vy, cos_body, sin_body;
  float reach, reach2, accel, inv_accel, speed, inv_speed, log2_decay;
  float cycles_per_rad;  // of turn: (180 / pi) / turn rate; 0 when he cannot turn
  double half_turn;      // cycles for 180 degrees (the bound)
  bool left;
};

FloatRunner float_runner(const SideRunner& s) {
  const Runner& r = s.runner;
  const double rad = r.body_deg * std::numbers::pi / 180.0;
  const double per_degree = r.turn_rate > 1e-9 ? 1.0 / r.turn_rate : 0.0;
  const auto f = [](double v) { return static_cast<float>(v); };
  return {f(r.position.x()), f(r.position.y()), f(r.velocity.x()), f(r.velocity.y()), f(std::cos(rad)),
          f(std::sin(rad)), f(r.reach), f(r.reach * r.reach), f(r.accel), f(1.0 / r.accel), f(r.run_speed),
          f(1.0 / r.run_speed), r.decay > 0 ? f(std::log2(r.decay)) : -1e30f,
          f(180.0 / std::numbers::pi * per_degree), 180.0 * per_degree, s.player.side == Side::Left};
}

// reach_time_parts(...).total() in float, branch-free (both sides computed, one kept).
inline float reach_time_of(const FloatRunner& r, float qx, float qy) {
  const float tx = qx - r.x, ty = qy - r.y;
  const float d2 = tx * tx + ty * ty;
  const float d = std::sqrt(d2);
  // The angle off the body less the free angle asin(reach / d), as one atan2 (reach_time.cpp).
  const float sin_off = std::abs(r.cos_body * ty - r.sin_body * tx), cos_off = r.cos_body * tx + r.sin_body * ty;
  const float cos_free = std::sqrt(std::max(0.0f, d2 - r.reach2));
  const float ay = sin_off * cos_free - cos_off * r.reach, ax = cos_off * cos_free + sin_off * r.reach;
  const float turn = ay > 0 ? atan2_upper(ay, ax) * r.cycles_per_rad : 0.0f;
  const float along = std::clamp((r.vx * tx + r.vy * ty) / std::max(d, 1e-6f), 0.0f, r.speed);
  const float u0 = along * exp2_approx(turn * r.log2_decay);  // along * decay^turn
  const float s = d - r.reach;
  const float accel_time = (r.speed - u0) * r.inv_accel;
  const float accel_distance = 0.5f * (u0 + r.speed) * accel_time;
  const float accelerating = (std::sqrt(std::max(0.0f, u0 * u0 + 2.0f * r.accel * s)) - u0) * r.inv_accel;
  const float running = accel_time + (s - accel_distance) * r.inv_speed;
  return d2 <= r.reach2 ? 0.0f : turn + (s <= accel_distance ? accelerating : running);
}

// The run from standing over `s` metres (reach_time's run with u0 = 0), in double.
double run_from_rest(const FloatRunner& r, double s) {
  if (s <= 0) return 0;
  const double accel_time = r.speed / static_cast<double>(r.accel);
  const double accel_distance = 0.5 * r.speed * accel_time;
  if (s <= accel_distance) return std::sqrt(2.0 * r.accel * s) / r.accel;
  return accel_time + (s - accel_distance) / r.speed;
}

struct Box {
  double x0, y0, x1, y1;  // the texel centres a tile holds
};

// Bounds of the runner's time anywhere in the box, cycles: from below, the straight run at full
// speed to its nearest point; from above, a half turn and a run from standing to its far corner.
// A little slack each way covers the float arithmetic of the cells.
double earliest(const FloatRunner& r, const Box& b) {
  const double dx = std::max({b.x0 - r.x, 0.0, r.x - b.x1}), dy = std::max({b.y0 - r.y, 0.0, r.y - b.y1});
  return std::max(0.0, std::hypot(dx, dy) - r.reach) / r.speed - 1e-3;
}
double latest(const FloatRunner& r, const Box& b) {
  const double dx = std::max(std::abs(b.x0 - r.x), std::abs(b.x1 - r.x));
  const double dy = std::max(std::abs(b.y0 - r.y), std::abs(b.y1 - r.y));
  return r.half_turn + run_from_rest(r, std::hypot(dx, dy) - r.reach) + 1e-3;
}

// Each side's best time per texel of one tile, the players who might be it only.
void tile_arrivals(std::span<const FloatRunner> runners, const ControlGridRequest& q, const std::vector<float>& xs,
                   const std::vector<float>& ys, int i0, int i1, int j0, int j1, std::vector<float>& left,
                   std::vector<float>& right) {
  const Box box{xs[static_cast<std::size_t>(i0)], ys[static_cast<std::size_t>(j0)],
                xs[static_cast<std::size_t>(i1 - 1)], ys[static_cast<std::size_t>(j1 - 1)]};
  double bound_left = kNeverCycles, bound_right = kNeverCycles;
  for (const FloatRunner& r : runners) (r.left ? bound_left : bound_right) = std::min(r.left ? bound_left : bound_right, latest(r, box));
  const int n = i1 - i0;
  const float* x = xs.data() + i0;
  for (const FloatRunner& runner : runners) {
    if (earliest(runner, box) >= (runner.left ? bound_left : bound_right)) continue;
    const FloatRunner r = runner;  // a copy: the stores below cannot change it, so it stays in registers
    for (int j = j0; j < j1; ++j) {
      float* best = (r.left ? left : right).data() + static_cast<std::size_t>(j) * static_cast<std::size_t>(q.width) + i0;
      const float y = ys[static_cast<std::size_t>(j)];
      for (int i = 0; i < n; ++i) best[i] = std::min(best[i], reach_time_of(r, x[i], y));
    }
  }
}

}  // namespace

void control_grid(std::span<const SideRunner> runners, const ControlGridRequest& q, std::vector<float>& out) {
  const int w = std::max(1, q.width), h = std::max(1, q.height);
  const std::size_t size = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  std::vector<FloatRunner> floats;
  for (const SideRunner& s : runners.first(std::min<std::size_t>(runners.size(), 22))) floats.push_back(float_runner(s));
  std::vector<float> xs(static_cast<std::size_t>(w)), ys(static_cast<std::size_t>(h));
  for (int i = 0; i < w; ++i) xs[static_cast<std::size_t>(i)] = static_cast<float>(-q.pitch_length / 2 + (i + 0.5) * q.pitch_length / w);
  for (int j = 0; j < h; ++j) ys[static_cast<std::size_t>(j)] = static_cast<float>(-q.pitch_width / 2 + (j + 0.5) * q.pitch_width / h);
  std::vector<float> left(size, static_cast<float>(kNeverCycles)), right(size, static_cast<float>(kNeverCycles));
  ControlGridRequest shape = q;
  shape.width = w;
  for (int j0 = 0; j0 < h; j0 += kControlTile)
    for (int i0 = 0; i0 < w; i0 += kControlTile)
      tile_arrivals(floats, shape, xs, ys, i0, std::min(w, i0 + kControlTile), j0, std::min(h, j0 + kControlTile), left,
                    right);
  out.resize(size);
  if (q.value == ControlValue::Margin) {
    for (std::size_t k = 0; k < size; ++k) out[k] = right[k] - left[k];
    return;
  }
  // P = 1 / (1 + e^(-lead / scale)) with lead = t_defending - t_attacking, e^x as 2^(x log2 e).
  const double scale = q.scale > 0 ? q.scale : kPitchControlScale;
  const float k_lead = static_cast<float>((q.attacking == Side::Left ? 1.0 : -1.0) * std::numbers::log2e / scale);
  for (std::size_t k = 0; k < size; ++k) out[k] = 1.0f / (1.0f + exp2_approx(-(right[k] - left[k]) * k_lead));
}

}  // namespace model
