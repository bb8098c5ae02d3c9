#pragma once
// A scratch file for the blocks the timeline moves out of memory (show_history.h): made in
// a directory ($TMPDIR, else /tmp) and unlinked at once, so it goes with the process
// however the process ends. One writer thread appends blocks (pwrite); any thread reads
// a block back by its extent (pread). Errors come back as text, never as a crash.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>

namespace monitor::detail {

struct SpillExtent {
  std::uint64_t offset = 0;
  std::uint32_t bytes = 0;      // as stored (deflated)
  std::uint32_t raw_bytes = 0;  // once inflated
};

class SpillFile {
 public:
  // Null and `error` ("cannot make a spill file in DIR: REASON") when it cannot be made.
  // An empty `dir` means default_dir().
  static std::unique_ptr<SpillFile> create(const std::string& dir, std::string& error);
  static std::string default_dir();  // $TMPDIR when set and not empty, else /tmp
  ~SpillFile();
  SpillFile(const SpillFile&) = delete;
  SpillFile& operator=(const SpillFile&) = delete;

  // Writer: stores `bytes` past the last block. False and `error` when it could not (disk
  // full, ...): then the block is not there, and the next append writes over what of it
  // reached the file.
  bool append(std::span<const std::byte> bytes, std::uint64_t& offset, std::string& error);
  // Any thread: the block at `offset`, exactly out.size() bytes of it.
  bool read(std::uint64_t offset, std::span<std::byte> out, std::string& error) const;
  std::uint64_t size() const { return end_; }  // writer only (readers: the extents)
  const std::string& dir() const { return dir_; }

 private:
  SpillFile(int fd, std::string dir) : fd_(fd), dir_(std::move(dir)) {}
  int fd_ = -1;
  std::string dir_;
  std::uint64_t end_ = 0;
};

}  // namespace monitor::detail
