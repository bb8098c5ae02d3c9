#include "monitor/gzip_whole.h"

#include <libdeflate.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <cstdlib>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace monitor {
namespace {

// DEFLATE cannot expand more than 1032:1, so a trailer claiming more is not believed.
constexpr std::size_t kMaxRatio = 1032;
constexpr std::size_t kMinCapacity = 1 << 16;

bool starts_gzip_member(std::string_view bytes) {
  return bytes.size() >= 2 && static_cast<unsigned char>(bytes[0]) == 0x1f &&
         static_cast<unsigned char>(bytes[1]) == 0x8b;
}

// The ISIZE field of the last member (the text size mod 2^32 when there is one member).
std::size_t last_member_size(std::string_view packed) {
  if (packed.size() < 18) return 0;
  const auto* t = reinterpret_cast<const unsigned char*>(packed.data() + packed.size() - 4);
  return std::uint32_t{t[0]} | (std::uint32_t{t[1]} << 8) | (std::uint32_t{t[2]} << 16) |
         (std::uint32_t{t[3]} << 24);
}

struct Decompressor {
  libdeflate_decompressor* d = libdeflate_alloc_decompressor();
  ~Decompressor() {
    if (d) libdeflate_free_decompressor(d);
  }
};

// A text of several MB is advised for transparent huge pages (its 2 MB-aligned interior):
// otherwise each 4 KB page of it is a page fault as inflate first writes it (~7,500 for
// game1, about half of a cold `fieldlens info` of its .gz, measured with perf stat). The
// memory stays malloc's, so a warm process still reuses what malloc kept (no new faults).
char* allocate_text(std::size_t size) {
  char* p = static_cast<char*>(std::malloc(size));
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t kHugePage = 2 << 20;
  const auto from = (reinterpret_cast<std::uintptr_t>(p) + kHugePage - 1) & ~(kHugePage - 1);
  const auto to = (reinterpret_cast<std::uintptr_t>(p) + size) & ~(kHugePage - 1);
  if (p != nullptr && to > from) madvise(reinterpret_cast<void*>(from), to - from, MADV_HUGEPAGE);  // advice
#endif
  return p;
}

// `text` grown to at least `capacity`, keeping its first `used` bytes.
bool grow(InflatedText& text, std::size_t& capacity, std::size_t wanted, std::size_t used) {
  std::unique_ptr<char[], InflatedText::Free> bigger(allocate_text(wanted));
  if (!bigger) return false;
  if (used > 0) std::memcpy(bigger.get(), text.bytes.get(), used);
  text.bytes = std::move(bigger);
  capacity = wanted;
  return true;
}

}  // namespace

void InflatedText::Free::operator()(char* p) const { std::free(p); }

std::optional<InflatedText> inflate_gzip_whole(std::string_view packed) {
  if (!starts_gzip_member(packed)) return std::nullopt;
  Decompressor dec;
  if (!dec.d) return std::nullopt;
  const std::size_t ceiling = packed.size() * kMaxRatio + kMinCapacity;
  // Exact for one member; more members grow the buffer as they come.
  std::size_t capacity = std::clamp(last_member_size(packed) + 1, kMinCapacity, ceiling);
  InflatedText text;
  if (!grow(text, capacity, capacity, 0)) return std::nullopt;
  while (!packed.empty()) {
    if (!starts_gzip_member(packed)) return std::nullopt;  // junk after a member: zlib says so
    std::size_t in_used = 0, out_made = 0;
    const libdeflate_result rc = libdeflate_gzip_decompress_ex(
        dec.d, packed.data(), packed.size(), text.bytes.get() + text.size, capacity - text.size,
        &in_used, &out_made);
    if (rc == LIBDEFLATE_INSUFFICIENT_SPACE) {
      if (capacity >= ceiling) return std::nullopt;
      if (!grow(text, capacity, std::min(ceiling, 2 * capacity), text.size)) return std::nullopt;
      continue;  // this member again, with room
    }
    if (rc != LIBDEFLATE_SUCCESS || in_used == 0) return std::nullopt;
    text.size += out_made;
    packed.remove_prefix(in_used);
  }
  return text;
}

}  // namespace monitor
