#include "monitor/spill_chunk.h"

#include <libdeflate.h>

#include <cstdint>
#include <cstring>
#include <memory>
#include <unordered_map>

#include "monitor/show_store.h"

namespace monitor::detail {
namespace {

constexpr std::uint32_t kMagic = 0x43534c46;  // "FLSC"
constexpr std::uint32_t kVersion = 1;
constexpr std::size_t kRecord = sizeof(PackedShow);
constexpr int kDeflateLevel = 1;  // ~3x either way; level 6 is twice the time for 5 % more

struct Header {
  std::uint32_t magic, version, shows, attrs, counter_bases, teams;
};

class Writer {
 public:
  void bytes(const void* p, std::size_t n) {
    const auto* b = static_cast<const std::byte*>(p);
    out.insert(out.end(), b, b + n);
  }
  template <class T>
  void value(const T& v) {
    bytes(&v, sizeof v);
  }
  std::vector<std::byte> out;
};

class Reader {
 public:
  explicit Reader(std::span<const std::byte> in) : in_(in) {}
  bool bytes(void* p, std::size_t n) {
    if (in_.size() - at_ < n) return false;
    std::memcpy(p, in_.data() + at_, n);
    at_ += n;
    return true;
  }
  template <class T>
  bool value(T& v) {
    return bytes(&v, sizeof v);
  }
  std::span<const std::byte> take(std::size_t n) {
    if (in_.size() - at_ < n) return {};
    const auto s = in_.subspan(at_, n);
    at_ += n;
    return s;
  }
  bool done() const { return at_ == in_.size(); }

 private:
  std::span<const std::byte> in_;
  std::size_t at_ = 0;
};

// Field by field: PlayerAttrs has padding, whose bytes are not values.
void put_attrs(Writer& w, const PlayerAttrs& a) {
  w.value(a.type_id);
  w.value(static_cast<std::uint8_t>((a.view_high ? 1 : 0) | (a.has_point ? 2 : 0)));
  for (double v : {a.view_width_deg, a.effort, a.recovery, a.focus_dist, a.focus_dir_deg, a.point_x, a.point_y})
    w.value(v);
}
bool get_attrs(Reader& r, PlayerAttrs& a) {
  std::uint8_t flags = 0;
  if (!r.value(a.type_id) || !r.value(flags)) return false;
  a.view_high = (flags & 1) != 0;
  a.has_point = (flags & 2) != 0;
  for (double* v : {&a.view_width_deg, &a.effort, &a.recovery, &a.focus_dist, &a.focus_dir_deg, &a.point_x, &a.point_y})
    if (!r.value(*v)) return false;
  return true;
}

void put_team(Writer& w, const model::Team& t) {
  w.value(static_cast<std::uint32_t>(t.name.size()));
  w.bytes(t.name.data(), t.name.size());
  w.value(static_cast<std::int32_t>(t.score));
  w.value(static_cast<std::uint8_t>(t.penalties ? 1 : 0));
  if (t.penalties) {
    w.value(static_cast<std::int32_t>(t.penalties->scored));
    w.value(static_cast<std::int32_t>(t.penalties->missed));
  }
}
bool get_team(Reader& r, model::Team& t) {
  std::uint32_t n = 0;
  std::int32_t score = 0;
  std::uint8_t has_penalties = 0;
  if (!r.value(n)) return false;
  const auto name = r.take(n);
  if (name.size() != n || !r.value(score) || !r.value(has_penalties)) return false;
  t.name.assign(reinterpret_cast<const char*>(name.data()), n);
  t.score = score;
  t.penalties.reset();
  if (has_penalties != 0) {
    std::int32_t scored = 0, missed = 0;
    if (!r.value(scored) || !r.value(missed)) return false;
    t.penalties = model::PenaltyScore{scored, missed};
  }
  return true;
}

// The index of `global` in the chunk's table, appending it on first use.
std::uint16_t local_index(std::unordered_map<std::uint16_t, std::uint16_t>& map, std::vector<std::uint16_t>& order,
                          std::uint16_t global) {
  const auto [it, added] = map.try_emplace(global, static_cast<std::uint16_t>(order.size()));
  if (added) order.push_back(global);
  return it->second;
}

std::uint16_t get16(const std::uint8_t* p) { return static_cast<std::uint16_t>(p[0] | (p[1] << 8)); }
void put16(std::uint8_t* p, std::uint16_t v) {
  p[0] = static_cast<std::uint8_t>(v);
  p[1] = static_cast<std::uint8_t>(v >> 8);
}

}  // namespace

std::size_t SpilledChunk::memory_bytes() const {
  std::size_t bytes = sizeof(*this) + shows.capacity() * sizeof(PackedShow) + attrs.capacity() * sizeof(PlayerAttrs) +
                      counter_bases.capacity() * sizeof(CounterBase) + teams.capacity() * sizeof(teams[0]);
  for (const auto& pair : teams) bytes += pair[0].name.capacity() + pair[1].name.capacity();
  return bytes;
}

std::vector<std::byte> encode_spill_chunk(std::span<const PackedShow> shows, const ShowStore& dicts,
                                          std::size_t& raw_bytes) {
  std::vector<PackedShow> records(shows.begin(), shows.end());
  std::unordered_map<std::uint16_t, std::uint16_t> attr_map, base_map, team_map;
  std::vector<std::uint16_t> attr_order, base_order, team_order;
  for (PackedShow& r : records) {
    if (r.flags & PackedShow::kWhole) continue;  // its show is kept whole in memory
    r.counter_base = local_index(base_map, base_order, r.counter_base);
    r.teams = local_index(team_map, team_order, r.teams);
    for (PackedPlayer& q : r.players) put16(q.attrs, local_index(attr_map, attr_order, get16(q.attrs)));
  }
  Writer w;
  w.value(Header{kMagic, kVersion, static_cast<std::uint32_t>(records.size()),
                 static_cast<std::uint32_t>(attr_order.size()), static_cast<std::uint32_t>(base_order.size()),
                 static_cast<std::uint32_t>(team_order.size())});
  const std::size_t at = w.out.size();
  w.out.resize(at + records.size() * kRecord);
  const auto* from = reinterpret_cast<const std::uint8_t*>(records.data());
  auto* to = reinterpret_cast<std::uint8_t*>(w.out.data() + at);
  const std::size_t n = records.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t b = 0; b < kRecord; ++b) to[b * n + i] = from[i * kRecord + b];
  for (std::uint16_t g : attr_order) put_attrs(w, dicts.attr(g));
  for (std::uint16_t g : base_order) w.value(dicts.counter_base(g));
  for (std::uint16_t g : team_order) {
    put_team(w, dicts.team_pair(g)[0]);
    put_team(w, dicts.team_pair(g)[1]);
  }
  raw_bytes = w.out.size();

  const std::unique_ptr<libdeflate_compressor, decltype(&libdeflate_free_compressor)> c(
      libdeflate_alloc_compressor(kDeflateLevel), libdeflate_free_compressor);
  if (!c) return {};
  std::vector<std::byte> packed(libdeflate_deflate_compress_bound(c.get(), raw_bytes));
  packed.resize(libdeflate_deflate_compress(c.get(), w.out.data(), raw_bytes, packed.data(), packed.size()));
  return packed;
}

std::optional<SpilledChunk> decode_spill_chunk(std::span<const std::byte> deflated, std::size_t raw_bytes,
                                               std::string& error) {
  std::vector<std::byte> raw(raw_bytes);
  const std::unique_ptr<libdeflate_decompressor, decltype(&libdeflate_free_decompressor)> d(
      libdeflate_alloc_decompressor(), libdeflate_free_decompressor);
  std::size_t got = 0;
  if (!d || libdeflate_deflate_decompress(d.get(), deflated.data(), deflated.size(), raw.data(), raw.size(), &got) !=
                LIBDEFLATE_SUCCESS ||
      got != raw_bytes) {
    error = "a spilled chunk does not inflate";
    return std::nullopt;
  }
  Reader r(raw);
  Header h{};
  if (!r.value(h) || h.magic != kMagic || h.version != kVersion || h.shows > 65536 || h.attrs > 65536 ||
      h.counter_bases > 65536 || h.teams > 65536) {
    error = "a spilled chunk has a bad header";
    return std::nullopt;
  }
  SpilledChunk chunk;
  const auto bytes = r.take(std::size_t{h.shows} * kRecord);
  if (bytes.size() != std::size_t{h.shows} * kRecord) {
    error = "a spilled chunk ends inside its shows";
    return std::nullopt;
  }
  chunk.shows.resize(h.shows);
  const auto* from = reinterpret_cast<const std::uint8_t*>(bytes.data());
  auto* to = reinterpret_cast<std::uint8_t*>(chunk.shows.data());
  const std::size_t n = h.shows;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t b = 0; b < kRecord; ++b) to[i * kRecord + b] = from[b * n + i];
  chunk.attrs.resize(h.attrs);
  chunk.counter_bases.resize(h.counter_bases);
  chunk.teams.resize(h.teams);
  bool ok = true;
  for (PlayerAttrs& a : chunk.attrs) ok = ok && get_attrs(r, a);
  for (CounterBase& b : chunk.counter_bases) ok = ok && r.value(b);
  for (auto& pair : chunk.teams) ok = ok && get_team(r, pair[0]) && get_team(r, pair[1]);
  if (!ok || !r.done()) {
    error = "a spilled chunk's tables are damaged";
    return std::nullopt;
  }
  for (const PackedShow& s : chunk.shows) {
    if (s.flags & PackedShow::kWhole) continue;
    bool fits = s.counter_base < h.counter_bases && s.teams < h.teams;
    for (const PackedPlayer& q : s.players) fits = fits && get16(q.attrs) < h.attrs;
    if (!fits) {
      error = "a spilled chunk's show points past its tables";
      return std::nullopt;
    }
  }
  return chunk;
}

}  // namespace monitor::detail
