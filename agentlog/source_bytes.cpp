#include "agentlog/source_bytes.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>

#include <cerrno>
#include <cstring>
#include <utility>
#include <vector>

namespace agentlog {

SourceBytes::~SourceBytes() { reset(); }

SourceBytes::SourceBytes(SourceBytes&& other) noexcept { *this = std::move(other); }

SourceBytes& SourceBytes::operator=(SourceBytes&& other) noexcept {
  if (this != &other) {
    reset();
    data_ = std::exchange(other.data_, nullptr);
    size_ = std::exchange(other.size_, 0);
    map_ = std::exchange(other.map_, nullptr);
    map_size_ = std::exchange(other.map_size_, 0);
    owned_ = std::move(other.owned_);
    if (map_ == nullptr && data_ != nullptr) data_ = owned_.data();  // a moved short string moves its bytes
  }
  return *this;
}

void SourceBytes::reset() {
  if (map_ != nullptr) ::munmap(map_, map_size_);
  map_ = nullptr;
  map_size_ = 0;
  owned_ = std::string();
  data_ = nullptr;
  size_ = 0;
}

SourceBytes SourceBytes::from_text(std::string_view text) {
  SourceBytes out;
  out.owned_.assign(text);
  out.data_ = out.owned_.data();
  out.size_ = out.owned_.size();
  return out;
}

void SourceBytes::release(std::size_t offset, std::size_t length) const {
  if (map_ == nullptr || offset >= map_size_) return;
  const std::size_t page = static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
  const std::size_t begin = offset / page * page;
  const std::size_t end = std::min(map_size_, offset + length) / page * page;
  if (end > begin) ::madvise(static_cast<char*>(map_) + begin, end - begin, MADV_DONTNEED);
}

namespace {

// Streams the whole .gz through zlib (members one after another); keeps the prefix on error.
std::string inflate_all(std::string_view packed, std::string& error) {
  std::string out;
  out.reserve(packed.size() * 8);
  z_stream z{};
  if (inflateInit2(&z, 15 + 32) != Z_OK) {
    error = "cannot start gzip inflate";
    return out;
  }
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(packed.data()));
  z.avail_in = static_cast<uInt>(packed.size());  // agent files are far below 4 GB packed
  std::vector<char> chunk(1 << 18);
  for (;;) {
    z.next_out = reinterpret_cast<Bytef*>(chunk.data());
    z.avail_out = static_cast<uInt>(chunk.size());
    const int rc = inflate(&z, Z_NO_FLUSH);
    out.append(chunk.data(), chunk.size() - z.avail_out);
    if (rc == Z_STREAM_END) {
      if (z.avail_in == 0) break;
      inflateReset(&z);  // another member follows
      continue;
    }
    if (rc != Z_OK) {
      error = "gzip data damaged after " + std::to_string(out.size()) + " unpacked bytes (" +
              (z.msg != nullptr ? std::string(z.msg) : std::string("zlib error ") + std::to_string(rc)) + ")";
      break;
    }
    if (z.avail_in == 0 && z.avail_out != 0) {
      error = "gzip data cut after " + std::to_string(out.size()) + " unpacked bytes";
      break;
    }
  }
  inflateEnd(&z);
  return out;
}

}  // namespace

SourceBytes SourceBytes::open(const std::string& path, std::string& error) {
  SourceBytes out;
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    error = std::string("cannot open: ") + std::strerror(errno);
    return out;
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    error = "not a regular file";
    ::close(fd);
    return out;
  }
  const auto size = static_cast<std::size_t>(st.st_size);
  if (size == 0) {
    ::close(fd);
    return out;
  }
  void* map = ::mmap(nullptr, size, PROT_READ, MAP_PRIVATE, fd, 0);
  ::close(fd);
  if (map == MAP_FAILED) {
    error = std::string("cannot map: ") + std::strerror(errno);
    return out;
  }
  const auto* bytes = static_cast<const unsigned char*>(map);
  if (size >= 2 && bytes[0] == 0x1f && bytes[1] == 0x8b) {
    out.owned_ = inflate_all({static_cast<const char*>(map), size}, error);
    ::munmap(map, size);
    out.owned_.shrink_to_fit();
    out.data_ = out.owned_.data();
    out.size_ = out.owned_.size();
    return out;
  }
  ::madvise(map, size, MADV_SEQUENTIAL);
  out.map_ = map;
  out.map_size_ = size;
  out.data_ = static_cast<const char*>(map);
  out.size_ = size;
  return out;
}

}  // namespace agentlog
