#include "agentlog/debug_capture_file.h"

#include <zlib.h>

#include <cerrno>
#include <cstring>

namespace agentlog {

DebugCaptureFile::~DebugCaptureFile() { close(); }

bool DebugCaptureFile::open(const std::string& path) {
  const bool gz = path.size() > 3 && path.compare(path.size() - 3, 3, ".gz") == 0;
  gz_ = gzopen(path.c_str(), gz ? "wb6" : "wbT");
  if (gz_ == nullptr) error_ = "cannot write '" + path + "': " + std::strerror(errno);
  return gz_ != nullptr;
}

void DebugCaptureFile::write(std::string_view datagram) {
  if (gz_ == nullptr || !error_.empty()) return;
  const auto n = static_cast<std::uint32_t>(datagram.size());
  const unsigned char length[4] = {static_cast<unsigned char>(n), static_cast<unsigned char>(n >> 8),
                                   static_cast<unsigned char>(n >> 16), static_cast<unsigned char>(n >> 24)};
  auto file = static_cast<gzFile>(gz_);
  if (gzwrite(file, length, 4) != 4 ||
      (n > 0 && gzwrite(file, datagram.data(), static_cast<unsigned>(n)) != static_cast<int>(n))) {
    int code = 0;
    error_ = std::string("write failed: ") + gzerror(file, &code);
    return;
  }
  ++records_;
}

bool DebugCaptureFile::close() {
  if (gz_ == nullptr) return error_.empty();
  if (gzclose(static_cast<gzFile>(gz_)) != Z_OK && error_.empty()) error_ = "closing failed";
  gz_ = nullptr;
  return error_.empty();
}

}  // namespace agentlog
