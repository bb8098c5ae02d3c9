// A stand-in for libFuzzer's main when the compiler has none (g++): runs every seed,
// then `--runs N` deterministic random mutations of them (flip, insert, erase, splice,
// cut), so CTest exercises the target on every build. Seeds: files and directories
// given on the command line; `*.rcg.gz` logs are cut into short lines at run time, or,
// after `--log-prefixes` (for targets that load a whole log), into whole-log prefixes.
#include <zlib.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

std::string read_all(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A few lines of each kind from a real log, each cut to at most 600 bytes.
void seeds_from_log(const std::string& path, std::vector<std::string>& seeds) {
  gzFile f = gzopen(path.c_str(), "rb");
  if (f == nullptr) return;
  std::string text;
  char buf[1 << 16];
  int n = 0;
  while ((n = gzread(f, buf, sizeof(buf))) > 0 && text.size() < (2u << 20)) text.append(buf, n);
  gzclose(f);
  int shows = 0, others = 0;
  for (std::size_t at = 0; at < text.size();) {
    std::size_t nl = text.find('\n', at);
    if (nl == std::string::npos) nl = text.size();
    const std::string line = text.substr(at, nl - at);
    at = nl + 1;
    const bool show = line.rfind("(show", 0) == 0;
    if ((show && shows < 8 && (shows++, true)) || (!show && others < 12 && (others++, true))) {
      seeds.push_back(line.substr(0, 600));
      if (show) seeds.push_back(line);  // one whole show too
    }
  }
}

// Whole logs for a target that loads one: the text's first 4 KB, 32 KB and 128 KB (header,
// params, types, the first shows), the header plus a 16 KB window from the middle, and the
// .gz file itself when it is small.
void prefixes_from_log(const std::string& path, std::vector<std::string>& seeds) {
  gzFile f = gzopen(path.c_str(), "rb");
  if (f == nullptr) return;
  std::string text;
  char buf[1 << 16];
  int n = 0;
  while ((n = gzread(f, buf, sizeof(buf))) > 0 && text.size() < (4u << 20)) text.append(buf, n);
  gzclose(f);
  for (const std::size_t size : {4096u, 32768u, 131072u}) seeds.push_back(text.substr(0, size));
  const std::size_t header = text.find('\n') + 1;
  if (header > 0 && text.size() > 2 * 16384) seeds.push_back(text.substr(0, header) + text.substr(text.size() / 2, 16384));
  const std::string packed = read_all(path);
  if (packed.size() <= (256u << 10)) seeds.push_back(packed);
}

// A few records of each mode from a real monitor capture ([uint32 LE length][datagram],
// gzip'd): binary datagrams for the binary target.
void seeds_from_capture(const std::string& path, std::vector<std::string>& seeds) {
  gzFile f = gzopen(path.c_str(), "rb");
  if (f == nullptr) return;
  std::string raw;
  char buf[1 << 16];
  int n = 0;
  while ((n = gzread(f, buf, sizeof(buf))) > 0 && raw.size() < (1u << 20)) raw.append(buf, n);
  gzclose(f);
  std::vector<int> per_mode(256, 0);
  for (std::size_t at = 0; at + 4 <= raw.size();) {
    const auto* p = reinterpret_cast<const unsigned char*>(raw.data() + at);
    const std::uint32_t len = p[0] | (p[1] << 8) | (p[2] << 16) | (std::uint32_t{p[3]} << 24);
    if (at + 4 + len > raw.size() || len < 2) break;
    const std::string record = raw.substr(at + 4, len);
    at += 4 + len;
    if (per_mode[static_cast<unsigned char>(record[1])]++ < 4) seeds.push_back(record);
  }
}

// Text files of agents (librcsc .log / .dcl, gzip'd): windows of about 4 KB cut at line
// starts, from the start, the middle and the end, plus a few single lines.
void seeds_from_text_gz(const std::string& path, std::vector<std::string>& seeds) {
  gzFile f = gzopen(path.c_str(), "rb");
  if (f == nullptr) return;
  std::string text;
  char buf[1 << 16];
  int n = 0;
  while ((n = gzread(f, buf, sizeof(buf))) > 0 && text.size() < (4u << 20)) text.append(buf, n);
  gzclose(f);
  for (const std::size_t from : {std::size_t{0}, text.size() / 3, text.size() / 2, text.size() * 9 / 10}) {
    const std::size_t begin = from == 0 ? 0 : text.find('\n', from) + 1;
    if (begin == 0 && from != 0) continue;
    const std::size_t end = text.find('\n', std::min(text.size(), begin + 4096));
    seeds.push_back(text.substr(begin, end == std::string::npos ? std::string::npos : end + 1 - begin));
    const std::size_t line_end = text.find('\n', begin);
    seeds.push_back(text.substr(begin, line_end == std::string::npos ? std::string::npos : line_end - begin));
  }
}

void run(const std::string& input) {
  LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(input.data()), input.size());
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> seeds;
  long runs = 20000;
  bool log_prefixes = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--runs" && i + 1 < argc) {
      runs = std::atol(argv[++i]);
      continue;
    }
    if (arg == "--log-prefixes") {
      log_prefixes = true;
      continue;
    }
    const std::filesystem::path p(arg);
    if (std::filesystem::is_directory(p)) {
      for (const auto& e : std::filesystem::directory_iterator(p))
        if (e.is_regular_file()) seeds.push_back(read_all(e.path()));
    } else if (arg.size() > 7 && arg.substr(arg.size() - 7) == ".rcg.gz") {
      if (std::filesystem::exists(p)) (log_prefixes ? prefixes_from_log : seeds_from_log)(arg, seeds);
    } else if (arg.size() > 7 && arg.substr(arg.size() - 7) == ".bin.gz") {
      if (std::filesystem::exists(p)) seeds_from_capture(arg, seeds);
    } else if (arg.size() > 7 && (arg.substr(arg.size() - 7) == ".log.gz" || arg.substr(arg.size() - 7) == ".dcl.gz")) {
      if (std::filesystem::exists(p)) seeds_from_text_gz(arg, seeds);
    } else if (std::filesystem::exists(p)) {
      seeds.push_back(read_all(p));
    }
  }
  if (seeds.empty()) {
    std::fprintf(stderr, "fuzz driver: no seeds\n");
    return 77;  // CTest's SKIP_RETURN_CODE where the seeds are fixtures that may be absent
  }
  for (const std::string& s : seeds) run(s);
  std::mt19937_64 rng(20261214);
  const char alphabet[] = "()\" \n\0-.0123456789exlrbvfspmct";
  for (long k = 0; k < runs; ++k) {
    std::string s = seeds[rng() % seeds.size()];
    const int edits = 1 + static_cast<int>(rng() % 8);
    for (int e = 0; e < edits; ++e) {
      const std::size_t at = s.empty() ? 0 : rng() % s.size();
      switch (rng() % 6) {
        case 0:
          if (!s.empty()) s[at] = static_cast<char>(s[at] ^ (1 << (rng() % 8)));
          break;
        case 1: s.insert(s.begin() + static_cast<long>(at), alphabet[rng() % (sizeof(alphabet) - 1)]); break;
        case 2:
          if (!s.empty()) s.erase(at, 1 + rng() % 8);
          break;
        case 3: {  // splice a piece of another seed
          const std::string& o = seeds[rng() % seeds.size()];
          if (!o.empty()) {
            const std::size_t from = rng() % o.size();
            s.insert(at, o.substr(from, 1 + rng() % 64));
          }
          break;
        }
        case 4: s.resize(at); break;
        default:
          if (!s.empty()) s[at] = static_cast<char>(rng());
          break;
      }
    }
    run(s);
  }
  std::printf("fuzz driver: %zu seeds, %ld mutations, no crash\n", seeds.size(), runs);
  return 0;
}
