#pragma once
// An array one writer appends to while readers index it without locks: elements live in
// fixed-size chunks that are never moved or reallocated; the size is published with
// release/acquire, so a reader sees every element below size() fully written.
#include <array>
#include <atomic>
#include <cstddef>
#include <memory>

namespace monitor::detail {

template <class T, int kChunkBits, std::size_t kMaxChunks>
class AppendOnlyArray {
 public:
  static constexpr std::size_t kChunkSize = std::size_t{1} << kChunkBits;
  static constexpr std::size_t kCapacity = kChunkSize * kMaxChunks;

  AppendOnlyArray() = default;
  AppendOnlyArray(const AppendOnlyArray&) = delete;
  AppendOnlyArray& operator=(const AppendOnlyArray&) = delete;
  ~AppendOnlyArray() {
    for (auto& c : chunks_) delete[] c.load(std::memory_order_relaxed);
  }

  std::size_t size() const { return size_.load(std::memory_order_acquire); }
  // Only for i < size() as seen by this thread.
  const T& operator[](std::size_t i) const {
    return chunks_[i >> kChunkBits].load(std::memory_order_acquire)[i & (kChunkSize - 1)];
  }
  // Writer only. False when full.
  bool push_back(T value) {
    const std::size_t n = size_.load(std::memory_order_relaxed);
    const std::size_t c = n >> kChunkBits;
    if (c >= kMaxChunks) return false;
    T* chunk = chunks_[c].load(std::memory_order_relaxed);
    if (chunk == nullptr) {
      chunk = new T[kChunkSize]();
      chunks_[c].store(chunk, std::memory_order_release);
      ++allocated_;
    }
    chunk[n & (kChunkSize - 1)] = std::move(value);
    size_.store(n + 1, std::memory_order_release);
    return true;
  }
  std::size_t memory_bytes() const {
    return sizeof(*this) + allocated_.load(std::memory_order_relaxed) * kChunkSize * sizeof(T);
  }

 private:
  std::array<std::atomic<T*>, kMaxChunks> chunks_{};
  std::atomic<std::size_t> size_{0};
  std::atomic<std::size_t> allocated_{0};
};

}  // namespace monitor::detail
