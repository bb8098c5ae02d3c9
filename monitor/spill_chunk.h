#pragma once
// The self-contained form in which a chunk of packed shows goes to the spill file: the
// records with their dictionary references renumbered into the chunk's own small tables
// (the player attributes, counter bases and team pairs it uses), so a spilled chunk needs
// none of the timeline's dictionaries and those can be freed with the chunks that used
// them. The records are stored byte-transposed (byte k of every record together: the
// slowly changing fields become long runs) and deflated, about 3x smaller on real shows.
#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "model/team.h"
#include "monitor/compact_show.h"

namespace monitor::detail {

struct ShowStore;

struct SpilledChunk {
  std::vector<PackedShow> shows;  // indices refer to the tables below (kWhole ones: unused)
  std::vector<PlayerAttrs> attrs;
  std::vector<CounterBase> counter_bases;
  std::vector<std::array<model::Team, 2>> teams;

  // For unpack_show.
  const PlayerAttrs& attr(std::size_t i) const { return attrs[i]; }
  const CounterBase& counter_base(std::size_t i) const { return counter_bases[i]; }
  const std::array<model::Team, 2>& team_pair(std::size_t i) const { return teams[i]; }
  std::size_t memory_bytes() const;
};

// `shows` packed against `dicts`, deflated (empty if libdeflate could not be set up);
// `raw_bytes` is the size before deflating.
std::vector<std::byte> encode_spill_chunk(std::span<const PackedShow> shows, const ShowStore& dicts,
                                          std::size_t& raw_bytes);
// The chunk back, or nullopt and `error` when the bytes are not one (every table index
// is checked, so a damaged file cannot make unpack_show read out of bounds).
std::optional<SpilledChunk> decode_spill_chunk(std::span<const std::byte> deflated, std::size_t raw_bytes,
                                               std::string& error);

}  // namespace monitor::detail
