#include "monitor/timeline.h"

#include <algorithm>
#include <stdexcept>

#include "monitor/packed_show_decoder.h"
#include "monitor/show_history.h"
#include "monitor/show_store.h"

namespace monitor {

using detail::PackedShow;
using detail::ShowHistory;

Timeline::Timeline() : history_(std::make_unique<ShowHistory>()) {}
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
  ShowHistory& h = *history_;
  const std::size_t index = h.size();
  if (index >= ShowHistory::kCapacity) return;  // full: drop (2M shows)
  detail::ShowStore& st = h.dictionaries_for_append();
  PackedShow rec{};
  rec.cycle = world.cycle;
  rec.sub_step = h.next_sub_step(world.cycle);
  const bool packed = st.pack(world, rec);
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
  h.push(rec, packed ? nullptr : &world);
}

bool Timeline::append_packed(const detail::PackedShow& show, const detail::ShowStore& from,
                             detail::ForeignIndex& map, bool own_play_mode, bool own_teams) {
  ShowHistory& h = *history_;
  const std::size_t index = h.size();
  if (index >= ShowHistory::kCapacity) return true;  // full: dropped, as append_show does
  detail::ShowStore& st = h.dictionaries_for_append();
  PackedShow rec;
  if (!st.import(show, from, map, rec)) return false;
  rec.flags = 0;
  rec.sub_step = h.next_sub_step(rec.cycle);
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
  h.push(rec, nullptr);
  return true;
}

bool Timeline::append_show_line(std::string_view line) {
  ShowHistory& h = *history_;
  const std::size_t index = h.size();
  // A full store and an unpackable play mode take the general path, which knows what to do.
  const int mode = static_cast<int>(current_mode_);  // this (the writer's) thread's own
  if (index >= ShowHistory::kCapacity || mode < 0 || mode > 255) return false;
  detail::ShowStore& st = h.dictionaries_for_append();
  PackedShow rec{};
  if (!decode_log_show_packed(line, st, rec)) return false;
  // A log show carries no play mode or teams: the current ones, so no change to note.
  if (!st.teams_of(current_teams_, rec.teams)) return false;
  rec.play_mode = static_cast<std::uint8_t>(mode);
  rec.sub_step = h.next_sub_step(rec.cycle);
  h.push(rec, nullptr);
  return true;
}

namespace {
std::size_t message_bytes(const ServerMessage& m) { return sizeof(ServerMessage) + m.text.capacity(); }
}  // namespace

void Timeline::add_message(ServerMessage message) {
  message.show_index = size();
  std::lock_guard lock(side_mutex_);
  message_bytes_ += message_bytes(message);
  messages_.push_back(std::move(message));
  while (message_bound_ > 0 && messages_.size() > message_bound_) {
    message_bytes_ -= message_bytes(messages_.front());
    messages_.pop_front();
    ++messages_dropped_;
  }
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

void Timeline::set_memory_bound(MemoryBound bound) {
  {
    std::lock_guard lock(side_mutex_);
    message_bound_ = bound.messages;
    while (message_bound_ > 0 && messages_.size() > message_bound_) {
      message_bytes_ -= message_bytes(messages_.front());
      messages_.pop_front();
      ++messages_dropped_;
    }
  }
  history_->set_bound(bound.shows, std::move(bound.spill_dir));
}

std::size_t Timeline::size() const { return history_->size(); }

model::WorldState Timeline::world(std::size_t index) const {
  if (index >= size()) throw std::out_of_range("Timeline::world: index past the last show");
  return history_->world(index);
}

ShowKey Timeline::key(std::size_t index) const {
  if (index >= size()) throw std::out_of_range("Timeline::key: index past the last show");
  const detail::KeyRecord& k = history_->key(index);
  return {k.cycle, k.sub_step};
}

std::optional<std::size_t> Timeline::index_of(int cycle, int sub_step) const {
  const std::size_t n = size();
  const ShowHistory& shows = *history_;
  if (!shows.keys_sorted()) {  // the server restarted: keys repeat, take the first
    for (std::size_t i = 0; i < n; ++i)
      if (shows.key(i).cycle == cycle && shows.key(i).sub_step == sub_step) return i;
    return std::nullopt;
  }
  std::size_t lo = 0, hi = n;
  while (lo < hi) {
    const std::size_t mid = lo + (hi - lo) / 2;
    const detail::KeyRecord& r = shows.key(mid);
    if (r.cycle < cycle || (r.cycle == cycle && r.sub_step < sub_step)) lo = mid + 1;
    else hi = mid;
  }
  if (lo < n && shows.key(lo).cycle == cycle && shows.key(lo).sub_step == sub_step) return lo;
  return std::nullopt;
}

std::size_t Timeline::index_at_or_after(int cycle) const {
  const std::size_t n = size();
  const ShowHistory& shows = *history_;
  if (!shows.keys_sorted()) {
    for (std::size_t i = 0; i < n; ++i)
      if (shows.key(i).cycle >= cycle) return i;
    return n;
  }
  std::size_t lo = 0, hi = n;
  while (lo < hi) {
    const std::size_t mid = lo + (hi - lo) / 2;
    if (shows.key(mid).cycle < cycle) lo = mid + 1;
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
  return {messages_.begin(), messages_.end()};
}

std::size_t Timeline::message_count() const {
  std::lock_guard lock(side_mutex_);
  return messages_dropped_ + messages_.size();
}

std::vector<ServerMessage> Timeline::messages_from(std::size_t first) const {
  std::lock_guard lock(side_mutex_);
  const std::size_t skip = first > messages_dropped_ ? first - messages_dropped_ : 0;
  if (skip >= messages_.size()) return {};
  return {messages_.begin() + static_cast<std::ptrdiff_t>(skip), messages_.end()};
}

std::size_t Timeline::memory_bytes() const {
  std::size_t bytes = sizeof(*this) + history_->memory_bytes();
  std::lock_guard lock(side_mutex_);
  bytes += message_bytes_;  // each message's own size is in it; the deque's blocks add ~1 %
  bytes += play_mode_changes_.capacity() * sizeof(PlayModeChange) +
           score_changes_.capacity() * (sizeof(ScoreChange) + 32) +
           player_type_changes_.capacity() * sizeof(PlayerTypeChange);
  bytes += (params_.server.values.size() + params_.player.values.size()) * 96;
  for (const auto& p : params_.player_type_params) bytes += p.values.size() * 96;
  return bytes;
}

std::size_t Timeline::uncompact_show_count() const { return history_->whole_count(); }

StorageStats Timeline::storage_stats() const {
  const detail::HistoryStats h = history_->stats();
  StorageStats s{h.shows_in_memory, h.shows_spilled, h.spill_file_bytes, h.chunk_reads, 0, h.status};
  std::lock_guard lock(side_mutex_);
  s.messages_dropped = messages_dropped_;
  return s;
}

}  // namespace monitor
