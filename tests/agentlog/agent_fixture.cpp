#include "tests/agentlog/agent_fixture.h"

#include <zlib.h>

#include <cstdint>
#include <filesystem>

namespace agentlog_test {

std::string fixture_dir() { return std::string(FIELDLENS_FIXTURES_DIR) + "/game5_debug"; }

bool fixture_present() { return std::filesystem::exists(fixture_dir() + "/HeliosR-10.log.gz"); }

std::string gunzip_file(const std::string& path) {
  gzFile f = gzopen(path.c_str(), "rb");
  if (f == nullptr) return {};
  std::string text;
  char buf[1 << 16];
  int n = 0;
  while ((n = gzread(f, buf, sizeof(buf))) > 0) text.append(buf, static_cast<std::size_t>(n));
  gzclose(f);
  return text;
}

std::vector<std::string> players() {
  std::vector<std::string> out;
  for (const char* team : {"HeliosL", "HeliosR"})
    for (int unum = 1; unum <= 11; ++unum) out.push_back(std::string(team) + "-" + std::to_string(unum));
  return out;
}

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t at = 0;
  while (at < text.size()) {
    std::size_t nl = text.find('\n', at);
    if (nl == std::string::npos) nl = text.size();
    lines.push_back(text.substr(at, nl - at));
    at = nl + 1;
  }
  return lines;
}

std::vector<std::string> debug_server_datagrams() {
  const std::string raw = gunzip_file(fixture_dir() + "/game5_debugserver.bin.gz");
  std::vector<std::string> out;
  for (std::size_t at = 0; at + 4 <= raw.size();) {
    const auto* p = reinterpret_cast<const unsigned char*>(raw.data() + at);
    const std::uint32_t len = p[0] | (p[1] << 8) | (p[2] << 16) | (std::uint32_t{p[3]} << 24);
    if (at + 4 + len > raw.size()) return {};
    out.emplace_back(raw.data() + at + 4, len);
    at += 4 + len;
  }
  return out;
}

}  // namespace agentlog_test
