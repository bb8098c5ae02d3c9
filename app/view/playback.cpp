#include "app/view/playback.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace fieldlens::view {

bool advance_playback(ViewState& view, double dt, std::size_t size) {
  if (!view.playing || size == 0) return false;
  view.play_accumulator += std::max(0.0, dt) * view.speed() * kShowsPerSecond;
  const double whole = std::floor(view.play_accumulator);
  if (whole < 1) return false;
  view.play_accumulator -= whole;
  const std::size_t before = view.current;
  const double target = static_cast<double>(view.current) + whole;
  view.current = target >= static_cast<double>(size - 1) ? size - 1 : static_cast<std::size_t>(target);
  if (view.current == size - 1) {
    view.playing = false;
    view.play_accumulator = 0;
  }
  return view.current != before;
}

std::optional<double> seconds_to_next_show(const ViewState& view) {
  if (!view.playing) return std::nullopt;
  return std::max(0.0, 1.0 - view.play_accumulator) / (view.speed() * kShowsPerSecond);
}

void seek(ViewState& view, std::size_t index, std::size_t size) {
  if (size == 0) {
    view.current = 0;
    return;
  }
  view.current = std::min(index, size - 1);
  view.follow_live = view.current == size - 1;
}

void step(ViewState& view, long delta, std::size_t size) {
  view.playing = false;
  const long target = static_cast<long>(view.current) + delta;
  seek(view, static_cast<std::size_t>(std::max(0L, target)), size);
}

std::size_t scrub_index(double x, double bar_x, double bar_width, std::size_t size) {
  if (size <= 1 || bar_width <= 0) return 0;
  const double t = std::clamp((x - bar_x) / bar_width, 0.0, 1.0);
  return static_cast<std::size_t>(std::lround(t * static_cast<double>(size - 1)));
}

double scrub_x(std::size_t index, double bar_x, double bar_width, std::size_t size) {
  if (size <= 1) return bar_x;
  return bar_x + bar_width * static_cast<double>(index) / static_cast<double>(size - 1);
}

std::optional<std::size_t> next_goal(const std::vector<TimelineMark>& marks, std::size_t current) {
  for (const TimelineMark& m : marks)
    if (m.kind == TimelineMark::Kind::Goal && m.show_index > current) return m.show_index;
  return std::nullopt;
}

std::optional<std::size_t> previous_goal(const std::vector<TimelineMark>& marks, std::size_t current) {
  std::optional<std::size_t> found;
  for (const TimelineMark& m : marks)
    if (m.kind == TimelineMark::Kind::Goal && m.show_index < current) found = m.show_index;
  return found;
}

void change_speed(ViewState& view, int delta_steps) {
  view.speed_step = std::clamp(view.speed_step + delta_steps, 0, static_cast<int>(kSpeeds.size()) - 1);
}

std::string game_clock(int cycle) {
  const int seconds = std::max(0, cycle) / 10;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%02d:%02d", seconds / 60, seconds % 60);
  return buf;
}

}  // namespace fieldlens::view
