#pragma once
// Reading rcssserver game logs (.rcg): text ULG4/5/6 (and binary v1-v3, binary_log_reader.h),
// plain or gzip (detected by the content's magic bytes 1f 8b, not the file name),
// streamed: inflated in chunks and parsed line by line as the bytes come. A bad or truncated file keeps every valid
// record before the fault and says where the fault is.
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "monitor/show_cycles.h"
#include "monitor/timeline.h"

namespace monitor {

struct LoadError {
  std::uint64_t byte_offset = 0;  // in the (unpacked) log text
  std::uint64_t line = 0;         // 1-based; 0 when the fault is not in a line (I/O, gzip)
  std::string message;            // says what and where, ready to print
};

// bytes_done/bytes_total count the input as stored (compressed bytes for .gz).
using Progress = std::function<void(std::uint64_t bytes_done, std::uint64_t bytes_total)>;

struct LoadResult {
  std::shared_ptr<Timeline> timeline;  // always non-null: every valid record before a fault
  std::optional<LoadError> error;
  int log_version = 0;                 // 1, 2, 3 (binary), 4, 5, 6
  double seconds = 0;
  std::uint64_t text_bytes = 0;        // unpacked bytes parsed
  bool gzip = false;
};

// Show lines are decoded on `threads` threads (0: one per core, at most kMaxLoadThreads);
// the timeline and any fault are the same for every thread count.
inline constexpr unsigned kMaxLoadThreads = 8;
LoadResult load_rcg_file(const std::string& path, const Progress& progress = {}, unsigned threads = 0);
LoadResult load_rcg_bytes(std::string_view bytes, const Progress& progress = {}, unsigned threads = 0);

// Appends into an existing timeline (e.g. one the GUI already shows).
LoadResult load_rcg_bytes_into(std::string_view bytes, std::shared_ptr<Timeline> timeline,
                               const Progress& progress = {}, unsigned threads = 0);

// `fieldlens info`'s reading: the lines as load_rcg_file reads them, and the same faults,
// except that a show line in the log's own layout (log_show_cycle) is read for its cycle
// only, into `cycles`, and not decoded: a fault inside its positions goes unseen. The
// timeline gets the rest (params, play modes, teams, messages, any other show), and
// `cycles` counts every show. The file is mapped, not copied, and read on one thread.
LoadResult scan_rcg_file(const std::string& path, ShowCycles& cycles, const Progress& progress = {});

}  // namespace monitor
