#pragma once
// Mesa's software rasterizer (llvmpipe under GLX) draws the window's back buffer into a System
// V shared-memory segment that the X server copies to the screen (MIT-SHM). The segment is new
// in each process, made when the context is made current, and its ~1,000 pages were faulted
// one by one (a SysV shm mapping has no fault-around) by the first frame's rasterizing on the
// window's thread: ~1,000 page faults, 5-8 ms of that thread's CPU right before the first
// frame is on screen. A short thread maps them all in one madvise(MADV_POPULATE_WRITE) while
// the window builds its first frame, on a core that is idle then (94444cc:BENCHMARKS.md "App: launch,
// 2026-12-15 13:00-14:50"). Only advice: where there is no such segment (another driver, no
// MIT-SHM) or the kernel is older than 5.14, nothing happens.
#include <cstdint>
#include <string_view>
#include <thread>
#include <vector>

namespace fieldlens::gui {

struct MappedRange {
  std::uintptr_t begin = 0, end = 0;
};

// The System V shared-memory mappings ("/SYSV") in the text of /proc/self/maps, writable ones only.
std::vector<MappedRange> writable_sysv_mappings(std::string_view proc_maps);

// Starts the thread (after the GL context is made current); the destructor waits for it.
class SharedBufferPrefault {
 public:
  SharedBufferPrefault();
  SharedBufferPrefault(const SharedBufferPrefault&) = delete;
  SharedBufferPrefault& operator=(const SharedBufferPrefault&) = delete;
  ~SharedBufferPrefault();

 private:
  std::thread thread_;
};

}  // namespace fieldlens::gui
