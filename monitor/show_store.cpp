#include "monitor/show_store.h"

namespace monitor::detail {

bool ShowStore::attrs_of(int slot, const model::Player& p, std::uint16_t& index) {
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
  return attrs_index_for(slot, a, index);
}

bool ShowStore::attrs_index_for(int slot, const PlayerAttrs& a, std::uint16_t& index) {
  auto& last = last_attrs[slot];
  if (last && last->first == a) {  // the usual case: nothing changed since the last show
    index = last->second;
    return true;
  }
  if (!attrs_index_of(a, index)) return false;
  last.emplace(a, index);
  return true;
}

bool ShowStore::attrs_index_of(const PlayerAttrs& a, std::uint16_t& index) {
  const auto it = attrs_index.find(a);
  if (it != attrs_index.end()) {
    index = it->second;
    return true;
  }
  if (attrs.size() >= 65535) return false;
  index = static_cast<std::uint16_t>(attrs.size());
  if (!attrs.push_back(a)) return false;
  attrs_index.emplace(a, index);
  return true;
}

bool ShowStore::teams_of(const std::array<model::Team, 2>& t, std::uint16_t& index) {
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

namespace {
bool counters_fit(const model::WorldState& w, const CounterBase& base) {
  for (int s = 0; s < kSlots; ++s)
    for (int c = 0; c < kCounters; ++c) {
      const std::int64_t d = std::int64_t{w.players[s].counters[c]} - base[s][c];
      if (d < 0 || d > 255) return false;
    }
  return true;
}
}  // namespace

// The base the show's counters are stored against, snapshotting a new one if needed.
bool ShowStore::counter_base_for(const model::WorldState& w, std::uint16_t& index) {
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
bool ShowStore::pack(const model::WorldState& w, PackedShow& out) {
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

std::size_t ShowStore::memory_bytes() const {
  std::size_t bytes = sizeof(*this) + counter_bases.memory_bytes() + attrs.memory_bytes() +
                      teams.memory_bytes() + team_strings_bytes;
  bytes += attrs_index.bucket_count() * sizeof(void*) +
           attrs_index.size() * (sizeof(PlayerAttrs) + 2 * sizeof(void*) + 8);
  return bytes;
}

bool ShowStore::import(const PackedShow& theirs, const ShowStore& from, ForeignIndex& map,
                       PackedShow& ours) {
  if (map.generation != generation) {  // the timeline started new dictionaries: map afresh
    map = ForeignIndex{};
    map.generation = generation;
  }
  ours = theirs;
  const auto mapped = [](std::vector<std::int32_t>& table, std::size_t i) -> std::int32_t& {
    if (table.size() <= i) table.resize(i + 1, -1);
    return table[i];
  };
  std::int32_t& base = mapped(map.counter_bases, theirs.counter_base);
  if (base < 0) {
    const std::size_t n = counter_bases.size();
    if (n >= 65535 || !counter_bases.push_back(from.counter_bases[theirs.counter_base])) return false;
    base = static_cast<std::int32_t>(n);
  }
  ours.counter_base = static_cast<std::uint16_t>(base);
  for (int s = 0; s < kSlots; ++s) {
    std::uint8_t* a = ours.players[s].attrs;
    std::int32_t& index = mapped(map.attrs, a[0] | (a[1] << 8));
    if (index < 0) {
      std::uint16_t found = 0;
      if (!attrs_index_of(from.attrs[a[0] | (a[1] << 8)], found)) return false;
      index = found;
    }
    a[0] = static_cast<std::uint8_t>(index);
    a[1] = static_cast<std::uint8_t>(index >> 8);
  }
  return true;
}

}  // namespace monitor::detail
