#include "app/gui/launch_trace.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>

#include <sys/resource.h>
#include <unistd.h>

#include "app/render/gl.h"

namespace fieldlens::gui {

double ms_since_process_start() {
  std::FILE* f = std::fopen("/proc/self/stat", "r");
  if (!f) return -1;
  char buf[1024] = {};
  const std::size_t n = std::fread(buf, 1, sizeof buf - 1, f);
  std::fclose(f);
  const char* p = std::strrchr(buf, ')');  // the command name may hold spaces
  if (!p || n == 0) return -1;
  unsigned long long start_ticks = 0;
  int field = 2;
  for (const char* q = p + 1; *q && field < 22; ++q)
    if (*q == ' ' && ++field == 22) start_ticks = std::strtoull(q + 1, nullptr, 10);
  timespec now{};
  clock_gettime(CLOCK_BOOTTIME, &now);
  const double hz = static_cast<double>(sysconf(_SC_CLK_TCK));
  return (static_cast<double>(now.tv_sec) + now.tv_nsec * 1e-9 - static_cast<double>(start_ticks) / hz) * 1000.0;
}

// The thread's wait for a core is the 2nd field of /proc/thread-self/schedstat: wall minus
// CPU minus that is time spent blocked (X replies).
void LaunchTrace::step(const char* what, const char* thread) const {
  if (!on_) return;
  timespec cpu{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &cpu);
  unsigned long long run_ns = 0, wait_ns = 0;
  if (std::FILE* f = std::fopen("/proc/thread-self/schedstat", "r")) {
    if (std::fscanf(f, "%llu %llu", &run_ns, &wait_ns) != 2) wait_ns = 0;
    std::fclose(f);
  }
  std::fprintf(stderr, "startup: %s at %.0f ms (%s CPU %.0f ms, waiting for a core %.0f ms)\n", what,
               ms_since_process_start(), thread, static_cast<double>(cpu.tv_sec) * 1000.0 + cpu.tv_nsec * 1e-6,
               static_cast<double>(wait_ns) * 1e-6);
}

void LaunchTrace::note(const std::string& text) const {
  if (on_) std::fprintf(stderr, "startup: %s\n", text.c_str());
}

void LaunchTrace::presented(std::size_t shows, bool whole_log) {
  if (!on_) return;
  if (!traced_first_ && shows > 0) {
    glFinish();
    traced_first_ = true;
    std::fprintf(stderr, "startup: first frame with %zu shows on screen at %.0f ms after exec\n", shows,
                 ms_since_process_start());
  }
  if (whole_log && !traced_loaded_) {
    glFinish();
    traced_loaded_ = true;
    rusage self{};
    getrusage(RUSAGE_SELF, &self);
    const double cpu_ms = (self.ru_utime.tv_sec + self.ru_stime.tv_sec) * 1e3 +
                          (self.ru_utime.tv_usec + self.ru_stime.tv_usec) * 1e-3;
    std::fprintf(stderr,
                 "startup: whole log (%zu shows) loaded and on screen at %.0f ms after exec (process CPU %.0f ms)\n",
                 shows, ms_since_process_start(), cpu_ms);
  }
}

}  // namespace fieldlens::gui
