#pragma once
// Whole-file reads for tests and benchmarks over the fixtures (no GoogleTest needed).
#include <zlib.h>

#include <cstddef>
#include <fstream>
#include <sstream>
#include <string>

namespace fieldlens::test {

// The file's bytes as they are; empty when it cannot be read.
inline std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A whole gzip file unpacked; empty when it cannot be read.
inline std::string gunzip_file(const std::string& path) {
  std::string out;
  gzFile f = gzopen(path.c_str(), "rb");
  if (f == nullptr) return out;
  char buf[1 << 16];
  int n = 0;
  while ((n = gzread(f, buf, sizeof(buf))) > 0) out.append(buf, static_cast<std::size_t>(n));
  gzclose(f);
  return out;
}

}  // namespace fieldlens::test
