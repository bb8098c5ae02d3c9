#pragma once
// The timeline's shows: packed records (compact_show.h) in chunks of 256, appended by ONE
// writer thread while any number of readers read without waiting for it, and, when a bound
// is set, only the most recent shows kept in memory: the oldest whole chunks past the bound
// go to a spill file (spill_file.h) in a self-contained form (spill_chunk.h) and are read
// back on demand into a small cache. The keys (cycle and sub-step, 8 bytes a show) stay in
// memory for the whole history, so lookups by cycle never touch the disk.
//
// Dictionaries (player attributes, counter bases, team pairs: show_store.h) come in
// generations. At a chunk boundary the writer starts a fresh ShowStore when the current one
// is close to its 16-bit index limit or, under a bound, has served `bound` shows; a chunk's
// records always point into the generation it was started in. A generation is freed once
// every chunk that used it is on disk, so under a bound the dictionaries are bounded too
// (without one, generations only lift the 65,535-entry limit for very long logs).
//
// Freeing while readers read. A spilled chunk's pointer is swapped to null only after its
// bytes are in the file, and the memory it pointed to (and a finished generation) is freed
// only when no reader can still hold the old pointer: every read of an in-memory chunk
// counts itself in that chunk's reader count around the read, and the writer frees a
// retired chunk once it sees the chunk's count at zero after the swap. Both sides are
// seq_cst: a reader either counted itself before the swap (the writer then waits for it to
// leave) or loaded the pointer after the swap and saw null. Only readers of the chunk at
// the spill frontier can delay that, for one unpack each; the writer does not wait for
// them unless several retired chunks pile up. Retired things are freed in order, and a
// generation after its last chunk, so a generation outlives every reader of its chunks.
// The spilled path has a mutex of its own, which only readers take.
#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "model/world_state.h"
#include "monitor/append_only_array.h"
#include "monitor/compact_show.h"
#include "monitor/show_store.h"
#include "monitor/spill_file.h"

namespace monitor::detail {

struct SpilledChunk;

struct KeyRecord {  // the part of a show that index lookups need
  std::int32_t cycle = 0;
  std::uint16_t sub_step = 0;
};

struct HistoryStats {
  std::size_t shows_in_memory = 0;
  std::size_t shows_spilled = 0;
  std::uint64_t spill_file_bytes = 0;
  std::uint64_t chunk_reads = 0;  // spilled chunks read back from the file (cache misses)
  std::string status;             // empty while every spill worked
};

class ShowHistory {
 public:
  static constexpr int kChunkBits = 8;
  static constexpr std::size_t kChunkSize = std::size_t{1} << kChunkBits;  // 256 shows, 237 KB
  static constexpr std::size_t kMaxChunks = 8192;
  static constexpr std::size_t kCapacity = kChunkSize * kMaxChunks;  // 2M shows: 58 h at 10/s
  static constexpr std::size_t kCachedChunks = 4;  // spilled chunks kept once read, ~1 MB
  // Under a bound a generation serves at least this many shows (a tiny bound in a test
  // would otherwise start one every chunk).
  static constexpr std::size_t kMinGenerationShows = 8 * kChunkSize;

  ShowHistory();
  ~ShowHistory();
  ShowHistory(const ShowHistory&) = delete;
  ShowHistory& operator=(const ShowHistory&) = delete;

  // ---- writer ----
  // The dictionaries the next show is packed against (may start a new generation).
  ShowStore& dictionaries_for_append();
  // The sub-step of a show at `cycle` appended after the last one (stoppages repeat a cycle:
  // 0, 1, 2, ...); also notes when cycles stop being in order.
  std::uint16_t next_sub_step(int cycle);
  // Appends `rec`, packed against dictionaries_for_append(); with `whole`, the show did not
  // pack and is kept as it is (rec only carries its key). False when full. Then spills what
  // the bound no longer holds.
  bool push(PackedShow rec, const model::WorldState* whole);
  // Keep the last `shows` in memory (0: all of them, the default); the spill file goes in
  // `dir` ("" = $TMPDIR, else /tmp), made at the first spill. Chunks already spilled stay
  // on disk if the bound is lifted.
  void set_bound(std::size_t shows, std::string dir);
  std::size_t bound() const { return bound_; }

  // ---- readers ----
  std::size_t size() const { return keys_.size(); }
  const KeyRecord& key(std::size_t index) const { return keys_[index]; }  // index < size()
  bool keys_sorted() const { return keys_sorted_.load(std::memory_order_acquire); }
  // index < size(). A spilled show that cannot be read back comes as an empty world of its
  // cycle (stats().status says why).
  model::WorldState world(std::size_t index) const;
  std::size_t memory_bytes() const;
  std::size_t whole_count() const;
  HistoryStats stats() const;

 private:
  struct ChunkBuffer {
    const ShowStore* dict = nullptr;  // the generation its records point into
    std::array<PackedShow, kChunkSize> shows;
  };
  struct Generation {
    std::unique_ptr<ShowStore> dict;
    std::size_t first_chunk = 0;
    std::size_t end_chunk = kMaxChunks;  // past its last chunk, once the next one started
  };
  struct Retired {  // a spilled chunk's memory, or (dict set) a generation past its last chunk
    std::size_t chunk = 0;
    std::unique_ptr<ChunkBuffer> buffer;
    std::unique_ptr<ShowStore> dict;
  };
  struct CachedChunk {
    std::size_t chunk = 0;
    std::shared_ptr<const SpilledChunk> data;
  };

  Generation make_generation(std::size_t first_chunk);
  bool needs_new_generation(const Generation& g, std::size_t size) const;
  void spill_due();
  bool spill_chunk(std::size_t chunk);
  void reclaim();
  void update_dictionary_bytes();
  std::shared_ptr<const SpilledChunk> spilled_chunk(std::size_t chunk) const;
  model::WorldState whole_show(std::size_t index) const;
  model::WorldState empty_show(std::size_t index) const;  // when its bytes are lost
  void note_error(const std::string& error) const;

  // Shared with readers.
  std::array<std::atomic<ChunkBuffer*>, kMaxChunks> chunks_{};  // null once spilled
  AppendOnlyArray<KeyRecord, 12, 512> keys_;                    // its size() publishes a show
  AppendOnlyArray<SpillExtent, 10, 8> extents_;                 // one per spilled chunk, in order
  std::atomic<bool> keys_sorted_{true};
  mutable std::mutex whole_mutex_;
  std::map<std::size_t, model::WorldState> whole_;  // shows that did not pack
  std::unique_ptr<SpillFile> file_;                 // set before the first chunk is spilled
  mutable std::array<std::atomic<std::uint32_t>, kMaxChunks> readers_{};  // per chunk
  std::atomic<std::size_t> chunks_spilled_{0};
  std::atomic<std::size_t> chunk_buffers_{0};  // allocated, not yet freed
  std::atomic<std::size_t> dictionary_bytes_{0};
  std::atomic<std::uint64_t> spill_file_bytes_{0};
  mutable std::atomic<std::uint64_t> chunk_reads_{0};
  mutable std::mutex cache_mutex_;  // the spilled path (readers only)
  mutable std::vector<CachedChunk> cache_;  // most recently used first
  mutable std::atomic<std::size_t> cache_bytes_{0};
  mutable std::mutex status_mutex_;
  mutable std::string status_;

  // Writer only.
  std::deque<Generation> generations_;  // oldest first; back() is the current one
  std::uint32_t next_generation_ = 0;
  std::size_t bound_ = 0;
  std::string spill_dir_;
  bool spill_stopped_ = false;  // after an error: the rest stays in memory
  std::deque<Retired> retired_;  // oldest first
};

}  // namespace monitor::detail
