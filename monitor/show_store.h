#pragma once
// The dictionaries that packed shows index (counter bases, player attributes, team pairs),
// and packing / unpacking against them. One writer appends; readers index without locks
// (see append_only_array.h). The records themselves live in the timeline's ShowHistory
// (show_history.h), which starts a fresh ShowStore (a new generation) when one fills up.
// A store can also pack shows on a helper thread (a log block parsed in parallel);
// import() then moves such a record into the timeline's store, re-indexing its
// dictionary references.
#include <array>
#include <cstdint>
#include <optional>
#include <unordered_map>
#include <utility>
#include <vector>

#include "model/world_state.h"
#include "monitor/append_only_array.h"
#include "monitor/compact_show.h"

namespace monitor::detail {

// Where the dictionary entries of another store went in this one (filled as used).
struct ForeignIndex {
  std::vector<std::int32_t> attrs;          // theirs -> ours, -1 until first used
  std::vector<std::int32_t> counter_bases;  // theirs -> ours, -1 until first used
  std::uint32_t generation = 0;             // of the store the entries point into
};

struct ShowStore {
  AppendOnlyArray<CounterBase, 4, 4096> counter_bases;        // uint16 index
  AppendOnlyArray<PlayerAttrs, 10, 64> attrs;                 // uint16 index
  AppendOnlyArray<std::array<model::Team, 2>, 6, 1024> teams;  // uint16 index
  // Writer-side lookups.
  std::unordered_map<PlayerAttrs, std::uint16_t, PlayerAttrsHash> attrs_index;
  std::array<std::optional<std::pair<PlayerAttrs, std::uint16_t>>, kSlots> last_attrs;  // per slot
  std::size_t team_strings_bytes = 0;
  std::uint32_t generation = 0;  // which of the timeline's successive stores this is

  bool attrs_of(int slot, const model::Player& p, std::uint16_t& index);
  // The same for attributes already gathered (the packed show decoder's).
  bool attrs_index_for(int slot, const PlayerAttrs& a, std::uint16_t& index);
  bool teams_of(const std::array<model::Team, 2>& t, std::uint16_t& index);
  // The base the show's counters are stored against, snapshotting a new one if needed.
  bool counter_base_for(const model::WorldState& w, std::uint16_t& index);
  // Packs everything but the header's cycle/sub_step; false when something does not fit.
  bool pack(const model::WorldState& w, PackedShow& out);
  // Any thread; `r` packed against this store, not kWhole.
  model::WorldState unpack(const PackedShow& r) const { return unpack_show(r, *this); }
  // The lookups unpack_show uses (index below the size the reader has seen published).
  const PlayerAttrs& attr(std::size_t i) const { return attrs[i]; }
  const CounterBase& counter_base(std::size_t i) const { return counter_bases[i]; }
  const std::array<model::Team, 2>& team_pair(std::size_t i) const { return teams[i]; }
  // The writer's estimate (the lookup tables are writer-side: call it on the writer).
  std::size_t memory_bytes() const;

  // `theirs`, packed by `from`, with its attribute and counter-base indices turned into
  // this store's (teams and play mode are left to the caller). False when a dictionary
  // is full; then nothing that matters was changed. `map` is started afresh when it was
  // filled for another generation.
  bool import(const PackedShow& theirs, const ShowStore& from, ForeignIndex& map, PackedShow& ours);

 private:
  bool attrs_index_of(const PlayerAttrs& a, std::uint16_t& index);
};

}  // namespace monitor::detail
