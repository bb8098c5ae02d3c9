#include "monitor/show_history.h"

#include <algorithm>
#include <thread>

#include "monitor/spill_chunk.h"

namespace monitor::detail {
namespace {

constexpr std::size_t kChunkMask = ShowHistory::kChunkSize - 1;
// Retired chunks the writer lets pile up (while a reader happens to be in the oldest one
// whenever it looks) before it waits for that reader to leave.
constexpr std::size_t kMaxRetired = 8;

class ReadGuard {
 public:
  explicit ReadGuard(std::atomic<std::uint32_t>& readers) : readers_(readers) {
    readers_.fetch_add(1, std::memory_order_seq_cst);
  }
  ~ReadGuard() { readers_.fetch_sub(1, std::memory_order_release); }
  ReadGuard(const ReadGuard&) = delete;
  ReadGuard& operator=(const ReadGuard&) = delete;

 private:
  std::atomic<std::uint32_t>& readers_;
};

}  // namespace

ShowHistory::ShowHistory() { generations_.push_back(make_generation(0)); }

ShowHistory::~ShowHistory() {
  for (auto& c : chunks_) delete c.load(std::memory_order_relaxed);
}

ShowHistory::Generation ShowHistory::make_generation(std::size_t first_chunk) {
  Generation g;
  g.dict = std::make_unique<ShowStore>();
  g.dict->generation = next_generation_++;
  g.first_chunk = first_chunk;
  return g;
}

bool ShowHistory::needs_new_generation(const Generation& g, std::size_t size) const {
  const ShowStore& d = *g.dict;
  // What one chunk can add at most (a line retried by the general decoder counts twice).
  constexpr std::size_t kChunkAttrs = 2 * kSlots * kChunkSize, kChunkOthers = 2 * kChunkSize;
  if (d.attrs.size() + kChunkAttrs > 65535 || d.counter_bases.size() + kChunkOthers > 65535 ||
      d.teams.size() + kChunkOthers > 65535)
    return true;
  return bound_ > 0 && size - g.first_chunk * kChunkSize >= std::max(bound_, kMinGenerationShows);
}

ShowStore& ShowHistory::dictionaries_for_append() {
  const std::size_t n = keys_.size();
  Generation& g = generations_.back();
  if ((n & kChunkMask) == 0 && n > g.first_chunk * kChunkSize && needs_new_generation(g, n)) {
    g.end_chunk = n >> kChunkBits;
    generations_.push_back(make_generation(n >> kChunkBits));
  }
  return *generations_.back().dict;
}

std::uint16_t ShowHistory::next_sub_step(int cycle) {
  const std::size_t n = keys_.size();
  if (n == 0) return 0;
  const KeyRecord& prev = keys_[n - 1];
  if (cycle < prev.cycle) keys_sorted_.store(false, std::memory_order_release);
  if (prev.cycle != cycle) return 0;
  return static_cast<std::uint16_t>(prev.sub_step == 0xFFFF ? 0xFFFF : prev.sub_step + 1);
}

bool ShowHistory::push(PackedShow rec, const model::WorldState* whole) {
  const std::size_t n = keys_.size();
  if (n >= kCapacity) return false;
  const std::size_t c = n >> kChunkBits;
  ChunkBuffer* buffer = chunks_[c].load(std::memory_order_relaxed);
  if (buffer == nullptr) {
    buffer = new ChunkBuffer;
    buffer->dict = generations_.back().dict.get();
    chunks_[c].store(buffer, std::memory_order_release);
    chunk_buffers_.fetch_add(1, std::memory_order_relaxed);
  }
  if (whole != nullptr) {
    rec.flags |= PackedShow::kWhole;
    std::lock_guard lock(whole_mutex_);
    whole_[n] = *whole;
  }
  buffer->shows[n & kChunkMask] = rec;
  keys_.push_back({rec.cycle, rec.sub_step});  // publishes the show
  if (bound_ > 0 && !spill_stopped_) spill_due();
  if (!retired_.empty()) reclaim();
  update_dictionary_bytes();
  return true;
}

void ShowHistory::set_bound(std::size_t shows, std::string dir) {
  bound_ = shows;
  if (!file_) spill_dir_ = std::move(dir);
  if (bound_ > 0 && !spill_stopped_) spill_due();
  update_dictionary_bytes();
}

void ShowHistory::spill_due() {
  const std::size_t n = keys_.size();
  for (std::size_t c = chunks_spilled_.load(std::memory_order_relaxed); (c + 1) * kChunkSize + bound_ <= n; ++c) {
    if (!spill_chunk(c)) {
      spill_stopped_ = true;
      return;
    }
  }
}

bool ShowHistory::spill_chunk(std::size_t c) {
  std::string error;
  if (!file_) {
    file_ = SpillFile::create(spill_dir_, error);
    if (!file_) {
      note_error(error);
      return false;
    }
  }
  ChunkBuffer* buffer = chunks_[c].load(std::memory_order_relaxed);
  std::size_t raw_bytes = 0;
  const std::vector<std::byte> blob = encode_spill_chunk(buffer->shows, *buffer->dict, raw_bytes);
  SpillExtent extent;
  if (blob.empty()) {
    note_error("cannot deflate a chunk for the spill file");
    return false;
  }
  if (!file_->append(blob, extent.offset, error)) {
    note_error(error);
    return false;
  }
  extent.bytes = static_cast<std::uint32_t>(blob.size());
  extent.raw_bytes = static_cast<std::uint32_t>(raw_bytes);
  extents_.push_back(extent);  // index c: chunks spill in order, from 0, none skipped
  spill_file_bytes_.store(file_->size(), std::memory_order_relaxed);
  chunks_[c].store(nullptr, std::memory_order_seq_cst);  // see the header: after the bytes
  chunks_spilled_.store(c + 1, std::memory_order_release);
  retired_.push_back(Retired{c, std::unique_ptr<ChunkBuffer>(buffer), nullptr});
  if (generations_.size() > 1 && generations_.front().end_chunk == c + 1) {
    retired_.push_back(Retired{c, nullptr, std::move(generations_.front().dict)});
    generations_.pop_front();
  }
  reclaim();
  return true;
}

void ShowHistory::reclaim() {
  while (!retired_.empty()) {
    const Retired& r = retired_.front();
    if (r.buffer && readers_[r.chunk].load(std::memory_order_seq_cst) != 0) {
      if (retired_.size() <= kMaxRetired) return;  // try again after the next show
      std::this_thread::yield();
      continue;
    }
    if (r.buffer) chunk_buffers_.fetch_sub(1, std::memory_order_relaxed);
    retired_.pop_front();
  }
}

void ShowHistory::update_dictionary_bytes() {
  std::size_t bytes = 0;
  for (const Generation& g : generations_) bytes += g.dict->memory_bytes();
  for (const Retired& r : retired_)
    if (r.dict) bytes += r.dict->memory_bytes();
  dictionary_bytes_.store(bytes, std::memory_order_relaxed);
}

void ShowHistory::note_error(const std::string& error) const {
  std::lock_guard lock(status_mutex_);
  if (status_.empty()) status_ = error;
}

model::WorldState ShowHistory::world(std::size_t index) const {
  const std::size_t c = index >> kChunkBits;
  {
    ReadGuard guard(readers_[c]);
    if (const ChunkBuffer* buffer = chunks_[c].load(std::memory_order_seq_cst)) {
      const PackedShow& r = buffer->shows[index & kChunkMask];
      if (!(r.flags & PackedShow::kWhole)) return buffer->dict->unpack(r);
      return whole_show(index);
    }
  }
  const std::shared_ptr<const SpilledChunk> chunk = spilled_chunk(c);
  if (!chunk) return empty_show(index);
  const PackedShow& r = chunk->shows[index & kChunkMask];
  if (!(r.flags & PackedShow::kWhole)) return unpack_show(r, *chunk);
  return whole_show(index);  // or a damaged spilled record that claims to be one
}

model::WorldState ShowHistory::whole_show(std::size_t index) const {
  {
    std::lock_guard lock(whole_mutex_);
    if (const auto it = whole_.find(index); it != whole_.end()) return it->second;
  }
  return empty_show(index);
}

model::WorldState ShowHistory::empty_show(std::size_t index) const {
  model::WorldState w;
  w.cycle = keys_[index].cycle;
  return w;
}

std::shared_ptr<const SpilledChunk> ShowHistory::spilled_chunk(std::size_t c) const {
  std::lock_guard lock(cache_mutex_);
  for (std::size_t i = 0; i < cache_.size(); ++i) {
    if (cache_[i].chunk != c) continue;
    std::rotate(cache_.begin(), cache_.begin() + static_cast<std::ptrdiff_t>(i),
                cache_.begin() + static_cast<std::ptrdiff_t>(i) + 1);
    return cache_.front().data;
  }
  // Seen null in chunks_, so the extent and the file were published before it.
  const SpillExtent extent = extents_[c];
  std::vector<std::byte> bytes(extent.bytes);
  std::string error;
  std::optional<SpilledChunk> chunk;
  if (file_->read(extent.offset, bytes, error)) chunk = decode_spill_chunk(bytes, extent.raw_bytes, error);
  if (!chunk || chunk->shows.size() != kChunkSize) {
    note_error("chunk " + std::to_string(c) + " of the spill file: " + (error.empty() ? "wrong size" : error));
    return nullptr;
  }
  chunk_reads_.fetch_add(1, std::memory_order_relaxed);
  auto data = std::make_shared<const SpilledChunk>(std::move(*chunk));
  cache_.insert(cache_.begin(), CachedChunk{c, data});
  if (cache_.size() > kCachedChunks) cache_.pop_back();
  std::size_t bytes_cached = 0;
  for (const CachedChunk& k : cache_) bytes_cached += k.data->memory_bytes();
  cache_bytes_.store(bytes_cached, std::memory_order_relaxed);
  return data;
}

std::size_t ShowHistory::memory_bytes() const {
  std::size_t bytes = sizeof(*this) + chunk_buffers_.load(std::memory_order_relaxed) * sizeof(ChunkBuffer) +
                      keys_.memory_bytes() + extents_.memory_bytes() +
                      dictionary_bytes_.load(std::memory_order_relaxed) + cache_bytes_.load(std::memory_order_relaxed);
  std::lock_guard lock(whole_mutex_);
  bytes += whole_.size() * (sizeof(model::WorldState) + 4 * sizeof(void*));
  return bytes;
}

std::size_t ShowHistory::whole_count() const {
  std::lock_guard lock(whole_mutex_);
  return whole_.size();
}

HistoryStats ShowHistory::stats() const {
  HistoryStats s;
  const std::size_t n = size();
  s.shows_spilled = std::min(n, chunks_spilled_.load(std::memory_order_acquire) * kChunkSize);
  s.shows_in_memory = n - s.shows_spilled;
  s.spill_file_bytes = spill_file_bytes_.load(std::memory_order_relaxed);
  s.chunk_reads = chunk_reads_.load(std::memory_order_relaxed);
  std::lock_guard lock(status_mutex_);
  s.status = status_;
  return s;
}

}  // namespace monitor::detail
