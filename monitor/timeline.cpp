#include "monitor/timeline.h"

#include <algorithm>
#include <stdexcept>
#include <unordered_map>

#include "monitor/append_only_array.h"
#include "monitor/compact_show.h"

namespace monitor {
namespace detail {

struct ShowStore {
  AppendOnlyArray<PackedShow, 8, 8192> shows;                 // up to 2M shows
  AppendOnlyArray<CounterBase, 4, 4096> counter_bases;        // uint16 index
  AppendOnlyArray<PlayerAttrs, 10, 64> attrs;                 // uint16 index
  AppendOnlyArray<std::array<model::Team, 2>, 6, 1024> teams;  // uint16 index
  // Writer-side lookups.
  std::unordered_map<PlayerAttrs, std::uint16_t, PlayerAttrsHash> attrs_index;
  std::array<std::optional<std::pair<PlayerAttrs, std::uint16_t>>, kSlots> last_attrs;  // per slot
  std::size_t team_strings_bytes = 0;
  std::atomic<bool> keys_sorted{true};
  // Shows that did not fit, whole.
  mutable std::mutex whole_mutex;
  std::map<std::size_t, model::WorldState> whole;

  bool attrs_of(int slot, const model::Player& p, std::uint16_t& index) {
    PlayerAttrs a;
    a.type_id = p.type_id;
    a.view_high = p.view_high;
    a.view_width_deg = p.view_width_deg;
    a.effort = p.effort;
    a.recovery = p.recovery;
    a.focus_dist = p.focus_dist;
    a.focus_dir_deg = p.focus_dir_deg;
    if (p.point_to) {
      a.has_point = true;
      a.point_x = p.point_to->x();
      a.point_y = p.point_to->y();
    }
    auto& last = last_attrs[slot];
    if (last && last->first == a) {  // the usual case: nothing changed since the last show
      index = last->second;
      return true;
    }
    const auto it = attrs_index.find(a);
    if (it != attrs_index.end()) {
      index = it->second;
      last.emplace(a, index);
      return true;
    }
    if (attrs.size() >= 65535) return false;
    index = static_cast<std::uint16_t>(attrs.size());
    if (!attrs.push_back(a)) return false;
    attrs_index.emplace(a, index);
    last.emplace(a, index);
    return true;
  }

  bool teams_of(const std::array<model::Team, 2>& t, std::uint16_t& index) {
    const std::size_t n = teams.size();
    if (n > 0 && teams[n - 1] == t) {
      index = static_cast<std::uint16_t>(n - 1);
      return true;
    }
    if (n >= 65535) return false;
    if (!teams.push_back(t)) return false;
    team_strings_bytes += t[0].name.capacity() + t[1].name.capacity();
    index = static_cast<std::uint16_t>(n);
    return true;
  }

  static bool counters_fit(const model::WorldState& w, const CounterBase& base) {
    for (int s = 0; s < kSlots; ++s)
      for (int c = 0; c < kCounters; ++c) {
        const std::int64_t d = std::int64_t{w.players[s].counters[c]} - base[s][c];
        if (d < 0 || d > 255) return false;
      }
    return true;
  }

  // The base the show's counters are stored against, snapshotting a new one if needed.
  bool counter_base_for(const model::WorldState& w, std::uint16_t& index) {
    const std::size_t n = counter_bases.size();
    if (n > 0 && counters_fit(w, counter_bases[n - 1])) {
      index = static_cast<std::uint16_t>(n - 1);
      return true;
    }
    if (n >= 65535) return false;
    CounterBase base{};
    for (int s = 0; s < kSlots; ++s)
      for (int c = 0; c < kCounters; ++c) base[s][c] = w.players[s].counters[c];
    if (!counter_bases.push_back(base)) return false;
    index = static_cast<std::uint16_t>(n);
    return true;
  }

  // Packs everything but the header's cycle/sub_step; false when something does not fit.
  bool pack(const model::WorldState& w, PackedShow& out) {
    const int mode = static_cast<int>(w.play_mode);
    if (mode < 0 || mode > 255) return false;
    out.play_mode = static_cast<std::uint8_t>(mode);
    if (!teams_of(w.teams, out.teams)) return false;
    std::int32_t m = 0;
    constexpr double kPos = 1e4, kAng = 1e3;
    const auto fixed = [&](double v, double scale, std::uint8_t* dst) {
      if (!encode_fixed(v, scale, m)) return false;
      put24(dst, m);
      return true;
    };
    if (!fixed(w.ball.position.x(), kPos, out.ball) || !fixed(w.ball.position.y(), kPos, out.ball + 3) ||
        !fixed(w.ball.velocity.x(), kPos, out.ball + 6) || !fixed(w.ball.velocity.y(), kPos, out.ball + 9))
      return false;
    if (!counter_base_for(w, out.counter_base)) return false;
    const CounterBase* base = &counter_bases[out.counter_base];
    for (int s = 0; s < kSlots; ++s) {
      const model::Player& p = w.players[s];
      PackedPlayer& q = out.players[s];
      const model::Side side = s < model::kMaxPlayersPerSide ? model::Side::Left : model::Side::Right;
      if (p.side != side || p.unum != s % model::kMaxPlayersPerSide + 1) return false;
      if (p.state > 0xFFFFFFu) return false;
      put24(q.state, static_cast<std::int32_t>(p.state));
      if (!fixed(p.position.x(), kPos, q.pos) || !fixed(p.position.y(), kPos, q.pos + 3) ||
          !fixed(p.velocity.x(), kPos, q.vel) || !fixed(p.velocity.y(), kPos, q.vel + 3) ||
          !fixed(p.body_deg, kAng, q.body) || !fixed(p.neck_deg, kAng, q.neck))
        return false;
      if (!encode_decimal24(p.stamina, m)) return false;
      put24(q.stamina, m);
      if (!encode_decimal24(p.stamina_capacity, m)) return false;
      put24(q.capacity, m);
      std::uint16_t a = 0;
      if (!attrs_of(s, p, a)) return false;
      q.attrs[0] = static_cast<std::uint8_t>(a);
      q.attrs[1] = static_cast<std::uint8_t>(a >> 8);
      q.attention = 0;
      if (p.attention_to) {
        const int u = p.attention_to->unum;
        if (u < 1 || u > 127) return false;
        q.attention = static_cast<std::uint8_t>(u | (p.attention_to->side == model::Side::Right ? 0x80 : 0));
      }
      for (int c = 0; c < kCounters; ++c) {
        const std::int64_t d = std::int64_t{p.counters[c]} - (*base)[s][c];
        if (d < 0 || d > 255) return false;
        q.counters[c] = static_cast<std::uint8_t>(d);
      }
    }
    return true;
  }

  model::WorldState unpack(std::size_t index) const {
    const PackedShow& r = shows[index];
    if (r.flags & PackedShow::kWhole) {
      std::lock_guard lock(whole_mutex);
      return whole.at(index);
    }
    const CounterBase& base = counter_bases[r.counter_base];
    model::WorldState w;
    w.cycle = r.cycle;
    w.play_mode = static_cast<model::PlayMode>(r.play_mode);
    w.teams = teams[r.teams];
    constexpr double kPos = 1e4, kAng = 1e3;
    w.ball.position = model::Vec2(decode_fixed(get24(r.ball), kPos), decode_fixed(get24(r.ball + 3), kPos));
    w.ball.velocity = model::Vec2(decode_fixed(get24(r.ball + 6), kPos), decode_fixed(get24(r.ball + 9), kPos));
    for (int s = 0; s < kSlots; ++s) {
      const PackedPlayer& q = r.players[s];
      model::Player& p = w.players[s];
      p.state = getu24(q.state);
      p.position = model::Vec2(decode_fixed(get24(q.pos), kPos), decode_fixed(get24(q.pos + 3), kPos));
      p.velocity = model::Vec2(decode_fixed(get24(q.vel), kPos), decode_fixed(get24(q.vel + 3), kPos));
      p.body_deg = decode_fixed(get24(q.body), kAng);
      p.neck_deg = decode_fixed(get24(q.neck), kAng);
      p.stamina = decode_decimal24(get24(q.stamina));
      p.stamina_capacity = decode_decimal24(get24(q.capacity));
      const PlayerAttrs& a = attrs[q.attrs[0] | (q.attrs[1] << 8)];
      p.type_id = a.type_id;
      p.view_high = a.view_high;
      p.view_width_deg = a.view_width_deg;
      p.effort = a.effort;
      p.recovery = a.recovery;
      p.focus_dist = a.focus_dist;
      p.focus_dir_deg = a.focus_dir_deg;
      if (a.has_point) p.point_to = model::Vec2(a.point_x, a.point_y);
      if (q.attention != 0)
        p.attention_to = model::PlayerRef{(q.attention & 0x80) ? model::Side::Right : model::Side::Left,
                                          q.attention & 0x7F};
      for (int c = 0; c < kCounters; ++c) p.counters[c] = base[s][c] + q.counters[c];
    }
    return w;
  }
};

}  // namespace detail

using detail::PackedShow;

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
  if (index > 0) {
    const PackedShow& prev = st.shows[index - 1];
    if (prev.cycle == world.cycle) {
      rec.sub_step = static_cast<std::uint16_t>(prev.sub_step == 0xFFFF ? 0xFFFF : prev.sub_step + 1);
    }
    if (world.cycle < prev.cycle) st.keys_sorted = false;
  }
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
