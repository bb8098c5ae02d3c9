#include "app/cli/bench_monitor.h"

#include <zlib.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "app/cli/bench_registry.h"
#include "app/embed/embedded_files.h"
#include "monitor/gzip_whole.h"
#include "monitor/rcg_reader.h"

namespace fieldlens::cli::bench_monitor {
namespace {

// The ISIZE trailer: the text size of a one-member .gz.
std::size_t gzip_text_size(std::string_view packed) {
  if (packed.size() < 18) return 0;
  const auto* t = reinterpret_cast<const unsigned char*>(packed.data() + packed.size() - 4);
  return t[0] | (std::size_t{t[1]} << 8) | (std::size_t{t[2]} << 16) | (std::size_t{t[3]} << 24);
}

// zlib's inflate in one call into a buffer sized once: the same work as libdeflate's
// whole-buffer inflate, so the two compare (no growing string, no small output buffer).
std::size_t zlib_inflate_whole(std::string_view packed, std::vector<char>& out) {
  z_stream zs{};
  if (inflateInit2(&zs, 15 + 16) != Z_OK) return 0;
  zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(packed.data()));
  zs.avail_in = static_cast<uInt>(packed.size());
  zs.next_out = reinterpret_cast<Bytef*>(out.data());
  zs.avail_out = static_cast<uInt>(out.size());
  inflate(&zs, Z_FINISH);
  const std::size_t n = zs.total_out;
  inflateEnd(&zs);
  return n;
}

std::string read_packed() {
  if (const char* path = std::getenv("FIELDLENS_BENCH_LOG")) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }
  if (!embedded::samples().empty()) return std::string(embedded::samples().front().bytes);
  return {};
}

// 0: one thread per core (the default of the loader); FIELDLENS_LOAD_THREADS=N forces N.
unsigned load_threads() {
  const char* v = std::getenv("FIELDLENS_LOAD_THREADS");
  if (v == nullptr) return 0;
  const long n = std::strtol(v, nullptr, 10);
  return n >= 1 && n <= static_cast<long>(monitor::kMaxLoadThreads) ? static_cast<unsigned>(n) : 0;
}

struct Timing {
  double wall_ms = 0, cpu_ms = 0;  // medians over the runs; cpu: the whole process (all threads)
};

// Like median_ms, and the process CPU time too (the steadier figure on a loaded machine).
Timing median_timing(int repetitions, const std::function<void()>& body) {
  body();  // warm-up
  std::vector<double> wall, cpu;
  for (int i = 0; i < repetitions; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = process_cpu_ms();
    body();
    cpu.push_back(process_cpu_ms() - c0);
    wall.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  const auto median = [](std::vector<double>& v) {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  };
  return {median(wall), median(cpu)};
}

}  // namespace

double log_load() {
  const std::string packed = read_packed();
  const unsigned threads = load_threads();
  const bool gzip = packed.size() >= 2 && static_cast<unsigned char>(packed[0]) == 0x1f &&
                    static_cast<unsigned char>(packed[1]) == 0x8b;
  std::string text = packed;
  if (gzip) {
    const auto inflated = monitor::inflate_gzip_whole(packed);
    text = inflated ? std::string(inflated->view()) : std::string();
  }
  std::size_t shows = 0;
  const Timing plain = median_timing(5, [&] { shows = monitor::load_rcg_bytes(text, {}, threads).timeline->size(); });
  const double mb = text.size() / 1e6;
  std::fprintf(stderr,
               "log_load: %zu shows, %.1f MB of text, threads %s: plain from memory %.1f ms wall (%.0f MB/s, "
               "%.0f shows/s), %.1f ms CPU\n",
               shows, mb, threads ? std::to_string(threads).c_str() : "auto", plain.wall_ms,
               mb / (plain.wall_ms / 1e3), shows / (plain.wall_ms / 1e3), plain.cpu_ms);
  if (gzip) {
    // The .gz load is libdeflate's inflate, then the parse; the two inflate lines time
    // each library alone into one buffer of the text's size.
    const Timing gz = median_timing(5, [&] { monitor::load_rcg_bytes(packed, {}, threads); });
    std::size_t made = 0;
    const Timing deflate_alone = median_timing(5, [&] {
      const auto t = monitor::inflate_gzip_whole(packed);
      made = t ? t->size : 0;
    });
    std::vector<char> out(std::max(gzip_text_size(packed), text.size()) + 1);
    const Timing zlib_alone = median_timing(5, [&] { made += zlib_inflate_whole(packed, out) & 1; });
    std::fprintf(stderr,
                 "log_load: .gz from memory %.1f ms wall (%.0f MB/s of text), %.1f ms CPU; inflate alone: "
                 "libdeflate %.1f ms wall / %.1f ms CPU, zlib %.1f ms wall / %.1f ms CPU\n",
                 gz.wall_ms, mb / (gz.wall_ms / 1e3), gz.cpu_ms, deflate_alone.wall_ms, deflate_alone.cpu_ms,
                 zlib_alone.wall_ms, zlib_alone.cpu_ms);
    if (made == 0) std::fprintf(stderr, "log_load: the .gz did not inflate\n");
  }
  return plain.wall_ms;
}

}  // namespace fieldlens::cli::bench_monitor
