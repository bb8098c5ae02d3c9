#include "app/cli/bench_monitor.h"

#include <zlib.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "app/cli/bench_registry.h"
#include "app/embed/embedded_files.h"
#include "monitor/rcg_reader.h"

namespace fieldlens::cli::bench_monitor {
namespace {

std::string gunzip(std::string_view packed) {
  if (packed.size() < 2 || static_cast<unsigned char>(packed[0]) != 0x1f) return std::string(packed);
  z_stream zs{};
  std::string out;
  if (inflateInit2(&zs, 15 + 16) != Z_OK) return out;
  zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(packed.data()));
  zs.avail_in = static_cast<uInt>(packed.size());
  char buf[1 << 16];
  int rc = Z_OK;
  while (rc == Z_OK) {
    zs.next_out = reinterpret_cast<Bytef*>(buf);
    zs.avail_out = sizeof(buf);
    rc = inflate(&zs, Z_NO_FLUSH);
    out.append(buf, sizeof(buf) - zs.avail_out);
  }
  inflateEnd(&zs);
  return out;
}

// Keeps a result alive so the timed work is not optimised away.
void benchmark_sink(std::size_t n) {
  static volatile std::size_t sink = 0;
  sink = sink + n;
}

}  // namespace

double log_load() {
  std::string packed;
  if (const char* path = std::getenv("FIELDLENS_BENCH_LOG")) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    packed = ss.str();
  } else if (!embedded::samples().empty()) {
    packed = std::string(embedded::samples().front().bytes);
  }
  const std::string text = gunzip(packed);
  std::size_t shows = 0;
  const double ms = median_ms(5, [&] { shows = monitor::load_rcg_bytes(text).timeline->size(); });
  std::fprintf(stderr, "log_load: %zu shows, %.1f MB of text, %.0f MB/s, %.0f shows/s (plain, from memory)\n",
               shows, text.size() / 1e6, text.size() / 1e6 / (ms / 1e3), shows / (ms / 1e3));
  if (packed.size() != text.size()) {  // the .gz too: inflate overlapped with the parse
    const double gz_ms = median_ms(5, [&] { monitor::load_rcg_bytes(packed); });
    const double inflate_ms = median_ms(5, [&] { benchmark_sink(gunzip(packed).size()); });
    std::fprintf(stderr, "log_load: .gz %.1f ms (%.0f MB/s of text), inflate alone %.1f ms\n", gz_ms,
                 text.size() / 1e6 / (gz_ms / 1e3), inflate_ms);
  }
  return ms;
}

}  // namespace fieldlens::cli::bench_monitor
