#include "monitor/timeline.h"

#include <algorithm>
#include <stdexcept>

#include "monitor/packed_show_decoder.h"
#include "monitor/show_store.h"

namespace monitor {

using detail::PackedShow;

namespace {

// The sub-step of a show at `cycle` appended after the store's last one (stoppages repeat a
// cycle: 0, 1, 2, ...); also notes in the store when its cycles stop being in order.
std::uint16_t next_sub_step(detail::ShowStore& st, int cycle) {
  const std::size_t n = st.shows.size();
  if (n == 0) return 0;
  const PackedShow& prev = st.shows[n - 1];
  if (cycle < prev.cycle) st.keys_sorted = false;
  if (prev.cycle != cycle) return 0;
  return static_cast<std::uint16_t>(prev.sub_step == 0xFFFF ? 0xFFFF : prev.sub_step + 1);
}

}  // namespace

Timeline::Timeline() : store_(std::make_unique<detail::ShowStore>()) {}
Timeline::~Timeline() = default;

void Timeline::set_params(GameParams params) {
  std::lock_guard lock(side_mutex_);
  params_ = std::move(params);
  params_.geometry = model::field_geometry_from(params_.server);
}

void Timeline::set_server_params(model::ParamSet numbers, StringParams strings) {
  std::lock_guard lock(side_mutex_);
  params_.server = std::move(numbers);
  params_.server_strings = std::move(strings);
  params_.has_server = true;
  params_.geometry = model::field_geometry_from(params_.server);
}

void Timeline::set_player_params(model::ParamSet numbers, StringParams strings) {
  std::lock_guard lock(side_mutex_);
  params_.player = std::move(numbers);
  params_.player_strings = std::move(strings);
  params_.has_player = true;
}

void Timeline::set_player_type(const model::PlayerType& type, model::ParamSet all) {
  if (type.id < 0 || type.id > 1000) return;
  std::lock_guard lock(side_mutex_);
  const auto id = static_cast<std::size_t>(type.id);
  if (params_.player_types.size() <= id) {
    for (std::size_t i = params_.player_types.size(); i <= id; ++i) {
      model::PlayerType t = model::default_player_type();
      t.id = static_cast<int>(i);
      params_.player_types.push_back(t);
    }
    params_.player_type_params.resize(id + 1);
  }
  params_.player_types[id] = type;
  params_.player_type_params[id] = std::move(all);
}

void Timeline::append_show(const model::WorldState& world) {
  detail::ShowStore& st = *store_;
  const std::size_t index = st.shows.size();
  if (index >= decltype(st.shows)::kCapacity) return;  // full: drop (2M shows)
  PackedShow rec{};
  rec.cycle = world.cycle;
  rec.sub_step = next_sub_step(st, world.cycle);
  if (!st.pack(world, rec)) {
    rec.flags |= PackedShow::kWhole;
    std::lock_guard lock(st.whole_mutex);
    st.whole[index] = world;
  }
  {
    std::lock_guard lock(side_mutex_);
    if (world.play_mode != current_mode_) {
      play_mode_changes_.push_back({index, world.cycle, world.play_mode});
      current_mode_ = world.play_mode;
    }
    if (world.teams != current_teams_) {
      score_changes_.push_back({index, world.cycle, world.teams[0], world.teams[1]});
      current_teams_ = world.teams;
    }
  }
  st.shows.push_back(rec);
}

bool Timeline::append_packed(const detail::PackedShow& show, const detail::ShowStore& from,
                             detail::ForeignIndex& map, bool own_play_mode, bool own_teams) {
  detail::ShowStore& st = *store_;
  const std::size_t index = st.shows.size();
  if (index >= decltype(st.shows)::kCapacity) return true;  // full: dropped, as append_show does
  PackedShow rec;
  if (!st.import(show, from, map, rec)) return false;
  rec.flags = 0;
  rec.sub_step = next_sub_step(st, rec.cycle);
  // Play mode and teams as the serial decoder would have set them.
  const model::PlayMode mode = own_play_mode ? static_cast<model::PlayMode>(show.play_mode) : current_mode_;
  const std::array<model::Team, 2>& teams = own_teams ? from.teams[show.teams] : current_teams_;
  rec.play_mode = static_cast<std::uint8_t>(mode);
  if (!st.teams_of(teams, rec.teams)) return false;
  {
    std::lock_guard lock(side_mutex_);
    if (mode != current_mode_) {
      play_mode_changes_.push_back({index, rec.cycle, mode});
      current_mode_ = mode;
    }
    if (teams != current_teams_) {
      score_changes_.push_back({index, rec.cycle, teams[0], teams[1]});
      current_teams_ = teams;
    }
  }
  st.shows.push_back(rec);
  return true;
}

bool Timeline::append_show_line(std::string_view line) {
  detail::ShowStore& st = *store_;
  const std::size_t index = st.shows.size();
  // A full store and an unpackable play mode take the general path, which knows what to do.
  const int mode = static_cast<int>(current_mode_);  // this (the writer's) thread's own
  if (index >= decltype(st.shows)::kCapacity || mode < 0 || mode > 255) return false;
  PackedShow rec{};
  if (!decode_log_show_packed(line, st, rec)) return false;
  // A log show carries no play mode or teams: the current ones, so no change to note.
  if (!st.teams_of(current_teams_, rec.teams)) return false;
  rec.play_mode = static_cast<std::uint8_t>(mode);
  rec.sub_step = next_sub_step(st, rec.cycle);
  st.shows.push_back(rec);
  return true;
}

void Timeline::add_message(ServerMessage message) {
  message.show_index = size();
  std::lock_guard lock(side_mutex_);
  message_bytes_ += sizeof(ServerMessage) + message.text.capacity();
  messages_.push_back(std::move(message));
}

void Timeline::set_player_type_of(PlayerTypeChange change) {
  change.show_index = size();
  std::lock_guard lock(side_mutex_);
  player_type_changes_.push_back(change);
}

void Timeline::note_play_mode(int cycle, model::PlayMode mode) {
  const std::size_t index = size();
  std::lock_guard lock(side_mutex_);
  play_mode_changes_.push_back({index, cycle, mode});
  current_mode_ = mode;
}

void Timeline::note_teams(int cycle, const model::Team& left, const model::Team& right) {
  const std::size_t index = size();
  std::lock_guard lock(side_mutex_);
  if (current_teams_[0] == left && current_teams_[1] == right) return;
  score_changes_.push_back({index, cycle, left, right});
  current_teams_ = {left, right};
}

model::PlayMode Timeline::current_play_mode() const {
  std::lock_guard lock(side_mutex_);
  return current_mode_;
}

std::array<model::Team, 2> Timeline::current_teams() const {
  std::lock_guard lock(side_mutex_);
  return current_teams_;
}

std::size_t Timeline::size() const { return store_->shows.size(); }

model::WorldState Timeline::world(std::size_t index) const {
  if (index >= size()) throw std::out_of_range("Timeline::world: index past the last show");
  return store_->unpack(index);
}

ShowKey Timeline::key(std::size_t index) const {
  if (index >= size()) throw std::out_of_range("Timeline::key: index past the last show");
  const PackedShow& r = store_->shows[index];
  return {r.cycle, r.sub_step};
}

std::optional<std::size_t> Timeline::index_of(int cycle, int sub_step) const {
  const std::size_t n = size();
  const auto& shows = store_->shows;
  if (!store_->keys_sorted) {  // the server restarted: keys repeat, take the first
    for (std::size_t i = 0; i < n; ++i)
      if (shows[i].cycle == cycle && shows[i].sub_step == sub_step) return i;
    return std::nullopt;
  }
  std::size_t lo = 0, hi = n;
  while (lo < hi) {
    const std::size_t mid = lo + (hi - lo) / 2;
    const PackedShow& r = shows[mid];
    if (r.cycle < cycle || (r.cycle == cycle && r.sub_step < sub_step)) lo = mid + 1;
    else hi = mid;
  }
  if (lo < n && shows[lo].cycle == cycle && shows[lo].sub_step == sub_step) return lo;
  return std::nullopt;
}

std::size_t Timeline::index_at_or_after(int cycle) const {
  const std::size_t n = size();
  const auto& shows = store_->shows;
  if (!store_->keys_sorted) {
    for (std::size_t i = 0; i < n; ++i)
      if (shows[i].cycle >= cycle) return i;
    return n;
  }
  std::size_t lo = 0, hi = n;
  while (lo < hi) {
    const std::size_t mid = lo + (hi - lo) / 2;
    if (shows[mid].cycle < cycle) lo = mid + 1;
    else hi = mid;
  }
  return lo;
}

std::vector<PlayModeChange> Timeline::play_mode_changes() const {
  std::lock_guard lock(side_mutex_);
  return play_mode_changes_;
}

std::vector<ScoreChange> Timeline::score_changes() const {
  std::lock_guard lock(side_mutex_);
  return score_changes_;
}

std::vector<PlayerTypeChange> Timeline::player_type_changes() const {
  std::lock_guard lock(side_mutex_);
  return player_type_changes_;
}

GameParams Timeline::params() const {
  std::lock_guard lock(side_mutex_);
  return params_;
}

model::FieldGeometry Timeline::geometry() const {
  std::lock_guard lock(side_mutex_);
  return params_.geometry;
}

model::PlayerTypes Timeline::player_types() const {
  std::lock_guard lock(side_mutex_);
  return params_.player_types;
}

std::vector<ServerMessage> Timeline::messages() const {
  std::lock_guard lock(side_mutex_);
  return messages_;
}

std::size_t Timeline::message_count() const {
  std::lock_guard lock(side_mutex_);
  return messages_.size();
}

std::vector<ServerMessage> Timeline::messages_from(std::size_t first) const {
  std::lock_guard lock(side_mutex_);
  if (first >= messages_.size()) return {};
  return {messages_.begin() + static_cast<std::ptrdiff_t>(first), messages_.end()};
}

std::size_t Timeline::memory_bytes() const {
  const detail::ShowStore& st = *store_;
  std::size_t bytes = sizeof(*this) + sizeof(st);
  bytes += st.shows.memory_bytes() + st.counter_bases.memory_bytes() + st.attrs.memory_bytes() +
           st.teams.memory_bytes() + st.team_strings_bytes;
  bytes += st.attrs_index.bucket_count() * sizeof(void*) +
           st.attrs_index.size() * (sizeof(detail::PlayerAttrs) + 2 * sizeof(void*) + 8);
  {
    std::lock_guard lock(st.whole_mutex);
    bytes += st.whole.size() * (sizeof(model::WorldState) + 4 * sizeof(void*));
  }
  std::lock_guard lock(side_mutex_);
  bytes += message_bytes_ + messages_.capacity() * sizeof(ServerMessage) - messages_.size() * sizeof(ServerMessage);
  bytes += play_mode_changes_.capacity() * sizeof(PlayModeChange) +
           score_changes_.capacity() * (sizeof(ScoreChange) + 32) +
           player_type_changes_.capacity() * sizeof(PlayerTypeChange);
  bytes += (params_.server.values.size() + params_.player.values.size()) * 96;
  for (const auto& p : params_.player_type_params) bytes += p.values.size() * 96;
  return bytes;
}

std::size_t Timeline::uncompact_show_count() const {
  std::lock_guard lock(store_->whole_mutex);
  return store_->whole.size();
}

}  // namespace monitor
