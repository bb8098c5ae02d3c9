#pragma once
// Debug-server datagrams saved as they came, in the fixtures' capture form: records of
// [uint32 little-endian length][datagram bytes], gzip when the name ends in .gz. Written by
// one thread (the receiver's tap); errors are kept and said at close.
#include <cstdint>
#include <string>
#include <string_view>

namespace agentlog {

class DebugCaptureFile {
 public:
  DebugCaptureFile() = default;
  ~DebugCaptureFile();
  DebugCaptureFile(const DebugCaptureFile&) = delete;
  DebugCaptureFile& operator=(const DebugCaptureFile&) = delete;

  bool open(const std::string& path);  // false: error() says why
  void write(std::string_view datagram);
  bool close();  // false when any write or the close failed
  std::uint64_t records() const { return records_; }
  const std::string& error() const { return error_; }

 private:
  void* gz_ = nullptr;  // gzFile (plain files too: gzopen "wT")
  std::uint64_t records_ = 0;
  std::string error_;
};

}  // namespace agentlog
