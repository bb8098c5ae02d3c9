#pragma once
// Reader of the fixtures' monitor captures: `NAME.bin.gz` holds gzip'd records
// [uint32 LE length][datagram bytes], exactly as received from rcssserver;
// `NAME.jsonl.gz` beside it holds one JSON object per record (`t` seconds since the
// dispinit, source `port`, first token `tok`, cycle `time`); `NAME.tx.jsonl.gz` what the
// recorder sent. Used to replay real server traffic (tests, benchmarks).
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace monitor {

struct CaptureRecord {
  std::string bytes;         // the datagram, untouched (text ones end with NUL)
  double t = 0;              // seconds since the dispinit was sent (0 without metadata)
  int port = 0;              // the server's source port (0 without metadata)
  std::string tok;           // "show", "msg", "server_param", ..., "?" = zlib, "bin:1" ...
  std::optional<int> cycle;  // `time`, for show and msg
};

struct CaptureSend {  // one line of NAME.tx.jsonl.gz
  double t = 0;
  int cycle = -1;
  int to_port = 0;
  std::string data;
};

struct CaptureLoad {
  std::vector<CaptureRecord> records;  // every record read before a fault
  std::optional<std::string> error;    // where and why reading stopped early
};

// Reads `path` (a .bin.gz, or a plain .bin) and, when it exists, the metadata file of the
// same stem. A metadata file that disagrees with the records (count, length) is an error,
// but the records are kept.
CaptureLoad load_capture(const std::string& bin_path);
// The records of an in-memory capture (plain or gzip, by content). No metadata.
CaptureLoad parse_capture_bytes(std::string_view bytes);
std::vector<CaptureSend> load_capture_sends(const std::string& tx_jsonl_path,
                                            std::string* error = nullptr);

// Whole file, gunzipped when it is gzip (by its magic bytes); nullopt + error if unreadable.
std::optional<std::string> read_maybe_gzip_file(const std::string& path,
                                                std::string* error = nullptr);

}  // namespace monitor
