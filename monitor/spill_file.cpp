#include "monitor/spill_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace monitor::detail {

std::string SpillFile::default_dir() {
  const char* tmp = std::getenv("TMPDIR");
  return tmp != nullptr && *tmp != '\0' ? std::string(tmp) : std::string("/tmp");
}

std::unique_ptr<SpillFile> SpillFile::create(const std::string& dir_in, std::string& error) {
  const std::string dir = dir_in.empty() ? default_dir() : dir_in;
  std::string pattern = dir + "/fieldlens-spill-XXXXXX";
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  const int fd = ::mkstemp(name.data());
  if (fd < 0) {
    error = "cannot make a spill file in " + dir + ": " + std::strerror(errno);
    return nullptr;
  }
  ::unlink(name.data());  // nothing left behind, whatever ends the process
  return std::unique_ptr<SpillFile>(new SpillFile(fd, dir));
}

SpillFile::~SpillFile() {
  if (fd_ >= 0) ::close(fd_);
}

bool SpillFile::append(std::span<const std::byte> bytes, std::uint64_t& offset, std::string& error) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::pwrite(fd_, bytes.data() + done, bytes.size() - done,
                               static_cast<off_t>(end_ + done));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      error = "writing the spill file in " + dir_ + " failed: " +
              (n < 0 ? std::strerror(errno) : "no progress");
      return false;
    }
    done += static_cast<std::size_t>(n);
  }
  offset = end_;
  end_ += bytes.size();
  return true;
}

bool SpillFile::read(std::uint64_t offset, std::span<std::byte> out, std::string& error) const {
  std::size_t done = 0;
  while (done < out.size()) {
    const ssize_t n = ::pread(fd_, out.data() + done, out.size() - done, static_cast<off_t>(offset + done));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      error = "reading the spill file in " + dir_ + " failed: " + (n < 0 ? std::strerror(errno) : "it ends early");
      return false;
    }
    done += static_cast<std::size_t>(n);
  }
  return true;
}

}  // namespace monitor::detail
