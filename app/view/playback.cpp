#include "app/view/playback.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace fieldlens::view {

namespace {

// Inside a loop the index wraps from its last show to its first (backwards: first to last);
// from outside it, playing enters it at the end it starts from.
std::size_t looped(std::size_t current, double whole, bool reverse, LoopRange range) {
  if (current < range.first || current > range.last) return reverse ? range.last : range.first;
  const double length = static_cast<double>(range.last - range.first + 1);
  double offset = static_cast<double>(current - range.first) + (reverse ? -whole : whole);
  offset -= length * std::floor(offset / length);
  return range.first + static_cast<std::size_t>(offset);
}

}  // namespace

bool advance_playback(ViewState& view, double dt, std::size_t size) {
  if (!view.playing || size == 0) return false;
  view.play_accumulator += std::max(0.0, dt) * view.speed() * kShowsPerSecond;
  const double whole = std::floor(view.play_accumulator);
  if (whole < 1) return false;
  view.play_accumulator -= whole;
  const std::size_t before = view.current;
  if (const auto range = clamped_loop(view.loop, size)) {
    view.current = looped(view.current, whole, view.reverse, *range);
    return view.current != before;
  }
  const std::size_t end = view.reverse ? 0 : size - 1;
  const double target = static_cast<double>(view.current) + (view.reverse ? -whole : whole);
  if (view.reverse) view.current = target <= 0 ? 0 : static_cast<std::size_t>(target);
  else view.current = target >= static_cast<double>(size - 1) ? size - 1 : static_cast<std::size_t>(target);
  if (view.current == end) {
    view.playing = false;
    view.play_accumulator = 0;
  }
  return view.current != before;
}

std::optional<LoopRange> clamped_loop(const std::optional<LoopRange>& loop, std::size_t size) {
  if (!loop || size == 0) return std::nullopt;
  const std::size_t last = std::min(loop->last, size - 1);
  if (loop->first > last) return std::nullopt;
  return LoopRange{loop->first, last};
}

LoopRange loop_with_end(const std::optional<LoopRange>& loop, std::size_t index, bool end, std::size_t size) {
  const std::size_t last_show = size == 0 ? 0 : size - 1;
  index = std::min(index, last_show);
  if (end) return {std::min(index, loop ? loop->first : 0), index};
  return {index, std::max(index, loop ? std::min(loop->last, last_show) : last_show)};
}

LoopRange loop_with_nearer_end(const std::optional<LoopRange>& loop, std::size_t current, std::size_t index) {
  if (!loop) return {std::min(current, index), std::max(current, index)};
  const auto gap = [](std::size_t a, std::size_t b) { return a > b ? a - b : b - a; };
  if (gap(index, loop->first) <= gap(index, loop->last)) return {std::min(index, loop->last), std::max(index, loop->last)};
  return {std::min(index, loop->first), std::max(index, loop->first)};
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
  view.live_frozen = false;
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
