#pragma once
// Opening a game for the views: a log file, or the bundled sample (embedded bytes).
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "monitor/rcg_reader.h"

namespace fieldlens::view {

// The sample excerpt from assets/sample/ (game1, cycles 1000-1200, a goal at 1138).
monitor::LoadResult load_sample();
std::string sample_name();

// A log file's bytes for the loader thread. open() only opens and checks it (cheap, on the
// caller's thread); load() maps a regular file read-only and pre-faults it in one call
// (MAP_POPULATE: no copy, no zero-filled buffer, no fault per page; page faults are dear on
// this VM) and reads anything else (a pipe) whole. bytes() is valid while the LogFile lives.
class LogFile {
 public:
  // nullopt and `error` naming `path` when it cannot be opened or is empty.
  static std::optional<LogFile> open(const std::string& path, std::string& error);
  LogFile(LogFile&& other) noexcept;
  LogFile& operator=(LogFile&&) = delete;
  LogFile(const LogFile&) = delete;
  ~LogFile();

  bool load(std::string& error);
  std::string_view bytes() const;

 private:
  LogFile(int fd, std::string path, std::size_t size) : fd_(fd), path_(std::move(path)), size_(size) {}
  int fd_ = -1;
  std::string path_;
  std::size_t size_ = 0;  // of a regular file; 0 when unknown (a pipe)
  void* map_ = nullptr;
  std::string read_;  // what was read when it could not be mapped
};

// One world as a whole timeline: a what-if scene's base or the sandbox, for the GUI and
// `render --scene` alike (so both draw the same marks and numbers).
std::shared_ptr<monitor::Timeline> world_timeline(const model::WorldState& world, const model::FieldGeometry& field,
                                                  const model::PlayerTypes& types);

// "cycles 1000..1200 (251 shows)" for messages.
std::string describe_range(const monitor::Timeline& timeline);

}  // namespace fieldlens::view
