#include "agentlog/source_bytes.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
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

void SourceBytes::prefetch(std::size_t offset, std::size_t length) const {
#ifdef MADV_POPULATE_READ
  if (map_ == nullptr || offset >= map_size_) return;
  const std::size_t page = static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
  const std::size_t begin = offset / page * page;
  const std::size_t end = std::min(map_size_, offset + length);
  if (end > begin) ::madvise(static_cast<char*>(map_) + begin, end - begin, MADV_POPULATE_READ);
#else
  (void)offset;
  (void)length;
#endif
}

namespace {

// Where inflated bytes go: memory up to `spill_above`, then an unlinked temp file (mapped at the
// end, so a big .gz costs page cache, not resident memory). Memory only if no temp file opens.
class InflateSink {
 public:
  explicit InflateSink(std::size_t spill_above) : spill_above_(spill_above) {}
  ~InflateSink() {
    if (fd_ >= 0) ::close(fd_);
  }
  InflateSink(const InflateSink&) = delete;
  InflateSink& operator=(const InflateSink&) = delete;

  bool append(const char* data, std::size_t n) {
    if (fd_ < 0 && !no_spill_ && text_.size() + n > spill_above_) start_spill();
    size_ += n;
    if (fd_ < 0) {
      text_.append(data, n);
      return true;
    }
    return write_all(data, n);
  }
  std::size_t size() const { return size_; }
  int fd() const { return fd_; }
  std::string take_text() { return std::move(text_); }

 private:
  void start_spill() {
    const std::string dir = std::filesystem::temp_directory_path().string();
    fd_ = ::open(dir.c_str(), O_TMPFILE | O_RDWR | O_CLOEXEC, 0600);
    if (fd_ < 0 || !write_all(text_.data(), text_.size())) {
      if (fd_ >= 0) ::close(fd_);
      fd_ = -1;
      no_spill_ = true;
      return;
    }
    text_ = std::string();
  }
  bool write_all(const char* data, std::size_t n) {
    while (n > 0) {
      const ssize_t w = ::write(fd_, data, n);
      if (w < 0 && errno == EINTR) continue;
      if (w <= 0) return false;
      data += w;
      n -= static_cast<std::size_t>(w);
    }
    return true;
  }
  std::size_t spill_above_;
  std::string text_;
  int fd_ = -1;
  bool no_spill_ = false;
  std::size_t size_ = 0;
};

// Streams the whole .gz through zlib (members one after another); keeps the prefix on error.
void inflate_all(std::string_view packed, InflateSink& sink, std::string& error) {
  z_stream z{};
  if (inflateInit2(&z, 15 + 32) != Z_OK) {
    error = "cannot start gzip inflate";
    return;
  }
  const char* next = packed.data();
  std::size_t left = packed.size();
  auto feed = [&] {  // zlib counts input in 32 bits: at most 1 GB at a time
    const std::size_t n = std::min<std::size_t>(left, std::size_t{1} << 30);
    z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(next));
    z.avail_in = static_cast<uInt>(n);
    next += n;
    left -= n;
  };
  feed();
  std::vector<char> chunk(1 << 18);
  for (;;) {
    if (z.avail_in == 0 && left > 0) feed();
    z.next_out = reinterpret_cast<Bytef*>(chunk.data());
    z.avail_out = static_cast<uInt>(chunk.size());
    const int rc = inflate(&z, Z_NO_FLUSH);
    if (!sink.append(chunk.data(), chunk.size() - z.avail_out)) {
      error = "cannot write the unpacked text to a temp file after " + std::to_string(sink.size()) + " bytes";
      break;
    }
    if (rc == Z_STREAM_END) {
      if (z.avail_in == 0 && left == 0) break;
      inflateReset(&z);  // another member follows
      continue;
    }
    if (rc != Z_OK && !(rc == Z_BUF_ERROR && left > 0)) {
      error = "gzip data damaged after " + std::to_string(sink.size()) + " unpacked bytes (" +
              (z.msg != nullptr ? std::string(z.msg) : std::string("zlib error ") + std::to_string(rc)) + ")";
      break;
    }
    if (z.avail_in == 0 && left == 0 && z.avail_out != 0) {
      error = "gzip data cut after " + std::to_string(sink.size()) + " unpacked bytes";
      break;
    }
  }
  inflateEnd(&z);
}

}  // namespace

SourceBytes SourceBytes::open(const std::string& path, std::string& error, std::size_t spill_above) {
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
    InflateSink sink(spill_above);
    inflate_all({static_cast<const char*>(map), size}, sink, error);
    ::munmap(map, size);
    if (sink.fd() >= 0 && sink.size() > 0) {
      void* inflated = ::mmap(nullptr, sink.size(), PROT_READ, MAP_PRIVATE, sink.fd(), 0);
      if (inflated != MAP_FAILED) {  // the mapping keeps the unlinked file until unmapped
        out.map_ = inflated;
        out.map_size_ = sink.size();
        out.data_ = static_cast<const char*>(inflated);
        out.size_ = sink.size();
        return out;
      }
      error = std::string("cannot map the unpacked temp file: ") + std::strerror(errno);
      return out;
    }
    out.owned_ = sink.take_text();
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
