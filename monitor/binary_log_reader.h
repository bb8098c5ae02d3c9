#pragma once
// Binary game logs (rcss-protocol.md §7), big-endian like the binary monitor protocols:
//  * v1: no header, the monitor's dispinfo_t structs (2052 bytes) back to back;
//  * v2: the 4 bytes `U L G 2`, then records of `short mode` + payload: SHOW_MODE (1)
//    showinfo_t (316, with play mode and teams), MSG_MODE (2) as below;
//  * v3: `U L G 3`, then `short mode` + payload records:
//      PARAM_MODE  (8) server_params_t (396)     PPARAM_MODE (9) player_params_t (132)
//      PT_MODE     (7) player_type_t (88)        PM_MODE     (5) 1 byte play mode
//      TEAM_MODE   (6) team_t[2] (36)            SHOW_MODE   (1) short_showinfo_t2 (1428)
//      MSG_MODE    (2) short board, short len, len bytes of text
// Fed piece by piece (the text reader hands over when it sees a binary start, gzip
// already inflated). A v3 show carries no play mode or teams: the last PM_MODE /
// TEAM_MODE record applies, as (playmode ..) / (team ..) lines do in text logs. A msg has
// no time: it gets the last show's cycle. A cut or unknown record stops reading with an
// error naming the record and its byte offset; everything before it is kept.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "model/play_mode.h"
#include "model/team.h"
#include "monitor/rcg_reader.h"
#include "monitor/timeline.h"

namespace monitor {

inline constexpr std::string_view kBinaryLogV3Magic{"ULG\x03", 4};
inline constexpr std::string_view kBinaryLogV2Magic{"ULG\x02", 4};

// 1, 2 or 3 when a log's first bytes (at least 4) start a binary log; nullopt for text.
std::optional<int> binary_log_version(std::string_view first_bytes);

class BinaryLogReader {
 public:
  explicit BinaryLogReader(Timeline& timeline) : timeline_(timeline) {}

  // More bytes of the log, from its first byte (the header) on; false once a fault is found.
  bool feed(std::string_view bytes);
  // The end of the input: bytes of a record left over are a fault. False on any fault.
  bool finish();

  const std::optional<LoadError>& error() const { return error_; }
  std::uint64_t offset() const { return offset_; }  // bytes consumed (whole records)
  std::uint64_t records() const { return records_; }
  int version() const { return version_; }  // 0 until the first bytes were seen

 private:
  // Parses whole records at the front of `bytes`; returns how many bytes they took.
  std::size_t records_in(std::string_view bytes);
  // One record at `bytes` (mode short included): its size, 0 if more bytes are needed,
  // nullopt on a fault (error_ set).
  std::optional<std::size_t> record(std::string_view bytes);
  std::optional<std::size_t> v1_record(std::string_view bytes);
  void fail(std::uint64_t at, std::string what);
  void flush_pending();

  Timeline& timeline_;
  std::string pending_;  // a record cut between two pieces
  std::uint64_t offset_ = 0;
  std::uint64_t records_ = 0;
  int version_ = 0;
  std::optional<model::PlayMode> mode_;  // from PM_MODE, for the next show
  std::optional<std::array<model::Team, 2>> teams_;  // from TEAM_MODE, for the next show
  std::optional<LoadError> error_;
};

}  // namespace monitor
