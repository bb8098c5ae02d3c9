#include "app/view/game_loading.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

#include "app/embed/embedded_files.h"

namespace fieldlens::view {

monitor::LoadResult load_sample() {
  const auto samples = embedded::samples();
  if (samples.empty()) {
    monitor::LoadResult result;
    result.timeline = std::make_shared<monitor::Timeline>();
    result.error = monitor::LoadError{0, 0, "no sample game was embedded (assets/sample/ is empty)"};
    return result;
  }
  return monitor::load_rcg_bytes(samples.front().bytes);
}

std::string sample_name() {
  const auto samples = embedded::samples();
  return samples.empty() ? "sample" : "sample " + std::string(samples.front().name);
}

std::optional<LogFile> LogFile::open(const std::string& path, std::string& error) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    error = "cannot open " + path + ": " + std::strerror(errno);
    return std::nullopt;
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0 || S_ISDIR(st.st_mode)) {
    error = "cannot read " + path + (S_ISDIR(st.st_mode) ? ": it is a directory" : "");
    ::close(fd);
    return std::nullopt;
  }
  const bool regular = S_ISREG(st.st_mode);
  if (regular && st.st_size == 0) {
    error = path + " is empty";
    ::close(fd);
    return std::nullopt;
  }
  return LogFile(fd, path, regular ? static_cast<std::size_t>(st.st_size) : 0);
}

LogFile::LogFile(LogFile&& other) noexcept
    : fd_(std::exchange(other.fd_, -1)),
      path_(std::move(other.path_)),
      size_(other.size_),
      map_(std::exchange(other.map_, nullptr)),
      read_(std::move(other.read_)) {}

LogFile::~LogFile() {
  if (map_) ::munmap(map_, size_);
  if (fd_ >= 0) ::close(fd_);
}

bool LogFile::load(std::string& error) {
  if (size_ > 0) {
    void* p = ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd_, 0);
    if (p != MAP_FAILED) {
      map_ = p;
      return true;
    }
  }
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd_, buffer, sizeof buffer);
    if (n > 0) read_.append(buffer, static_cast<std::size_t>(n));
    else if (n == 0) break;
    else if (errno != EINTR) {
      error = "read error in " + path_ + ": " + std::strerror(errno);
      return false;
    }
  }
  if (read_.empty()) {
    error = path_ + " is empty";
    return false;
  }
  return true;
}

std::string_view LogFile::bytes() const {
  if (map_) return {static_cast<const char*>(map_), size_};
  return read_;
}

std::string describe_range(const monitor::Timeline& timeline) {
  if (timeline.empty()) return "no shows";
  return "cycles " + std::to_string(timeline.key(0).cycle) + ".." +
         std::to_string(timeline.key(timeline.size() - 1).cycle) + " (" + std::to_string(timeline.size()) +
         " shows)";
}

std::shared_ptr<monitor::Timeline> world_timeline(const model::WorldState& world, const model::FieldGeometry& field,
                                                  const model::PlayerTypes& types) {
  auto timeline = std::make_shared<monitor::Timeline>();
  monitor::GameParams params;
  // The timeline derives its geometry from these server_param names (field_geometry_from).
  params.server.values = {{"pitch_length", field.pitch_length}, {"pitch_width", field.pitch_width},
                          {"goal_width", field.goal_width}, {"ball_size", field.ball_size}};
  params.player_types = types;
  timeline->set_params(std::move(params));
  timeline->append_show(world);
  return timeline;
}

}  // namespace fieldlens::view
