#pragma once
// The bytes of one agent file: a plain file is mapped read-only (nothing copied), a .gz is
// inflated once: into memory, or past kSpillAbove (8 MB) into an unlinked temp file that is
// mapped (a full game's 65 MB a player then costs page cache, not resident memory). Readers
// keep offsets into these bytes, never the text as objects.
#include <cstddef>
#include <string>
#include <string_view>

namespace agentlog {

class SourceBytes {
 public:
  SourceBytes() = default;
  ~SourceBytes();
  SourceBytes(SourceBytes&& other) noexcept;
  SourceBytes& operator=(SourceBytes&& other) noexcept;
  SourceBytes(const SourceBytes&) = delete;
  SourceBytes& operator=(const SourceBytes&) = delete;

  // A file (gzip when it starts with the gzip magic); on failure `error` says why and the
  // result holds what could be read (a cut .gz keeps its inflated prefix).
  static constexpr std::size_t kSpillAbove = std::size_t{8} << 20;  // a full game's .dcl is ~10 MB
  static SourceBytes open(const std::string& path, std::string& error, std::size_t spill_above = kSpillAbove);
  // Bytes handed in (tests, fuzz): copied.
  static SourceBytes from_text(std::string_view text);

  std::string_view view() const { return {data_, size_}; }
  bool mapped() const { return map_ != nullptr; }  // a plain file or a spilled .gz
  // Lets the kernel drop the resident pages of [offset, offset + length) of a mapped file (they
  // stay in the page cache): a scan over 1.5 GB keeps resident memory small. No-op otherwise.
  void release(std::size_t offset, std::size_t length) const;
  // Maps the pages of [offset, offset + length) in one call (MADV_POPULATE_READ) instead of a
  // page fault each 4 KB; a hint only, no-op where unsupported or not mapped.
  void prefetch(std::size_t offset, std::size_t length) const;

 private:
  void reset();
  const char* data_ = nullptr;
  std::size_t size_ = 0;
  void* map_ = nullptr;  // mmap base when mapped
  std::size_t map_size_ = 0;
  std::string owned_;  // inflated .gz or handed-in text
};

}  // namespace agentlog
