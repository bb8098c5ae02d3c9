#include "app/gui/shared_buffer_prefault.h"

#include <sys/mman.h>
#include <sys/prctl.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace fieldlens::gui {

std::vector<MappedRange> writable_sysv_mappings(std::string_view proc_maps) {
  std::vector<MappedRange> out;
  while (!proc_maps.empty()) {
    const std::size_t nl = proc_maps.find('\n');
    const std::string_view line = proc_maps.substr(0, nl);
    proc_maps.remove_prefix(nl == std::string_view::npos ? proc_maps.size() : nl + 1);
    // "7fd0183f0000-7fd018800000 rw-s 00000000 00:01 655400   /SYSV00000000 (deleted)"
    const std::size_t dash = line.find('-');
    const std::size_t space = line.find(' ');
    if (dash == std::string_view::npos || space == std::string_view::npos || dash > space) continue;
    if (line.find(" /SYSV") == std::string_view::npos || line.substr(space + 1, 2) != "rw") continue;
    const std::string begin(line.substr(0, dash)), end(line.substr(dash + 1, space - dash - 1));
    char* begin_end = nullptr;
    char* end_end = nullptr;
    const std::uintptr_t b = std::strtoull(begin.c_str(), &begin_end, 16);
    const std::uintptr_t e = std::strtoull(end.c_str(), &end_end, 16);
    if (*begin_end != '\0' || *end_end != '\0' || begin.empty() || end.empty() || e <= b) continue;
    out.push_back({b, e});
  }
  return out;
}

namespace {

std::string read_proc_maps() {
  std::string text;
  if (std::FILE* f = std::fopen("/proc/self/maps", "r")) {
    char chunk[16384];
    std::size_t n = 0;
    while ((n = std::fread(chunk, 1, sizeof chunk, f)) > 0) text.append(chunk, n);
    std::fclose(f);
  }
  return text;
}

}  // namespace

SharedBufferPrefault::SharedBufferPrefault() {
  thread_ = std::thread([] {
    prctl(PR_SET_NAME, "fieldlens:shm");
#ifdef MADV_POPULATE_WRITE
    for (const MappedRange& r : writable_sysv_mappings(read_proc_maps()))
      madvise(reinterpret_cast<void*>(r.begin), r.end - r.begin, MADV_POPULATE_WRITE);
#endif
  });
}

SharedBufferPrefault::~SharedBufferPrefault() {
  if (thread_.joinable()) thread_.join();
}

}  // namespace fieldlens::gui
