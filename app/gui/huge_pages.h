#pragma once
// The window's process runs with glibc's transparent huge pages for malloc
// (GLIBC_TUNABLES=glibc.malloc.hugetlb=1): page faults are dear on this VM (5-8 us each) and
// a launch with game1 takes ~20,000 of them, most in memory that Mesa, LLVM and the log loader
// malloc and touch once; with 2 MB pages half of them go, and 60-70 ms of the main thread's CPU
// (94444cc:BENCHMARKS.md "App: launch"). glibc reads its tunables only at exec, so the GUI starts itself
// again with them, once. GLIBC_TUNABLES=glibc.malloc.hugetlb=0 keeps 4 KB pages.
#include <optional>
#include <string>
#include <string_view>

namespace fieldlens::gui {

// The GLIBC_TUNABLES to start again with, or nullopt when there is nothing to gain: the
// tunable is set already (by the user, or by the first start), or the kernel's THP mode
// (the text of /sys/kernel/mm/transparent_hugepage/enabled, e.g. "always [madvise] never")
// is "never" or unknown. `current` is GLIBC_TUNABLES now (nullptr when unset).
std::optional<std::string> tunables_with_huge_pages(const char* current, std::string_view thp_mode);

// Starts this executable again (same pid, arguments and start time; its path from
// /proc/self/exe) with tunables_with_huge_pages(); returns only when that is not needed or
// the exec failed.
void restart_with_huge_pages(char** argv);

}  // namespace fieldlens::gui
