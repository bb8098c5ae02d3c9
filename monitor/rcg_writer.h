#pragma once
// Writing text v6 game logs (ULG6), plain or gzip, from a Timeline: whole
// (write_rcg) or incrementally while a game is recorded (RcgWriter::sync).
// Numbers are printed in their shortest exact form, so a log read, written and read
// again gives an equal timeline.
#include <cstdio>
#include <memory>
#include <optional>
#include <ostream>
#include <string>

#include "monitor/timeline.h"

namespace monitor {

class RcgWriter {
 public:
  RcgWriter();
  ~RcgWriter();  // closes
  RcgWriter(const RcgWriter&) = delete;
  RcgWriter& operator=(const RcgWriter&) = delete;

  // False (and error()) when the file cannot be created.
  bool open(const std::string& path, bool gzip);
  // Plain text into a caller's stream (kept open by the caller).
  bool open_stream(std::ostream& out);
  // Writes everything of `timeline` not yet written: the header, then params as they
  // become known (a server_param / player_param / player_type that arrives or changes
  // after shows were written goes out then: readers apply it wherever it stands), then
  // play-mode / team / msg lines and shows in arrival order.
  bool sync(const Timeline& timeline);
  // Flushes and closes; writes any pending tail. False on an I/O error.
  bool close();
  bool is_open() const;
  const std::string& error() const { return error_; }
  std::size_t shows_written() const { return shows_written_; }

 private:
  struct Sink;
  bool put(std::string_view bytes);
  void put_new_params(std::string& out, const GameParams& params);

  std::unique_ptr<Sink> sink_;
  std::string error_;
  std::string buffer_;
  bool header_written_ = false;
  GameParams params_written_;  // what the file holds so far (player types: as written)
  std::size_t written_types_ = 0;
  std::size_t shows_written_ = 0;
  std::size_t play_modes_written_ = 0;
  std::size_t scores_written_ = 0;
  std::size_t messages_written_ = 0;
};

// The whole timeline as a log. False (with `error`) on an I/O error.
bool write_rcg(const Timeline& timeline, const std::string& path, bool gzip,
               std::string* error = nullptr);
// Plain text into a stream (tests, pipes).
bool write_rcg(const Timeline& timeline, std::ostream& out);

// One show line in log form: (show T ((b) ...) player x 22).
std::string format_show_line(const model::WorldState& world);

}  // namespace monitor
