#pragma once
// Moving through the shows: play, step, scrub, jump to goals. Pure functions of the view
// state and the source's size/marks, so they are tested without pixels.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "app/view/show_source.h"
#include "app/view/view_state.h"

namespace fieldlens::view {

inline constexpr double kShowsPerSecond = 10.0;  // rcssserver: 100 ms per cycle

// Advances `view.current` by dt seconds of playback, backwards when view.reverse; stops at the
// end (the first show backwards), or wraps inside view.loop. Returns true when the index changed.
bool advance_playback(ViewState& view, double dt_seconds, std::size_t size);
// While playing: seconds until advance_playback next moves to a new show (the window sleeps
// that long, so 1x draws 10 frames a second and nothing in between); nullopt when paused.
std::optional<double> seconds_to_next_show(const ViewState& view);
// Step by `delta` shows (clamped); stops playing, leaves live follow when not at the end.
void step(ViewState& view, long delta, std::size_t size);
void seek(ViewState& view, std::size_t index, std::size_t size);
// The show under x on a scrubber bar [bar_x, bar_x + bar_width) with `size` shows.
std::size_t scrub_index(double x, double bar_x, double bar_width, std::size_t size);
double scrub_x(std::size_t index, double bar_x, double bar_width, std::size_t size);
// The next/previous goal mark strictly after/before `current`, if any.
std::optional<std::size_t> next_goal(const std::vector<TimelineMark>& marks, std::size_t current);
std::optional<std::size_t> previous_goal(const std::vector<TimelineMark>& marks, std::size_t current);
void change_speed(ViewState& view, int delta_steps);
// The loop cut to a source of `size` shows; none when it lies past the end or there is none.
std::optional<LoopRange> clamped_loop(const std::optional<LoopRange>& loop, std::size_t size);
// [ / ]: the loop with its first (end = false) or last show moved to `index`; the other end
// stays (none yet: the first or the last show), pushed along when it would cross.
LoopRange loop_with_end(const std::optional<LoopRange>& loop, std::size_t index, bool end, std::size_t size);
// Shift+click on the scrubber at `index`: the loop's nearer end moves there; with no loop,
// the loop spans the current show and `index`.
LoopRange loop_with_nearer_end(const std::optional<LoopRange>& loop, std::size_t current, std::size_t index);
// Game clock of a cycle as rcssmonitor shows it: "mm:ss" at 10 cycles a second.
std::string game_clock(int cycle);

}  // namespace fieldlens::view
