#include "app/gui/huge_pages.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>

namespace fieldlens::gui {

std::optional<std::string> tunables_with_huge_pages(const char* current, std::string_view thp_mode) {
  const bool advisable = thp_mode.find("[always]") != std::string_view::npos ||
                         thp_mode.find("[madvise]") != std::string_view::npos;
  if (!advisable) return std::nullopt;
  const std::string_view now = current ? current : "";
  if (now.find("glibc.malloc.hugetlb=") != std::string_view::npos) return std::nullopt;
  std::string out(now);
  if (!out.empty()) out += ':';
  out += "glibc.malloc.hugetlb=1";
  return out;
}

void restart_with_huge_pages(char** argv) {
  char mode[128] = {};
  if (std::FILE* f = std::fopen("/sys/kernel/mm/transparent_hugepage/enabled", "r")) {
    const std::size_t n = std::fread(mode, 1, sizeof mode - 1, f);
    mode[n] = '\0';
    std::fclose(f);
  }
  const std::optional<std::string> tunables = tunables_with_huge_pages(std::getenv("GLIBC_TUNABLES"), mode);
  if (!tunables || setenv("GLIBC_TUNABLES", tunables->c_str(), 1) != 0) return;
  // The file's own path where it can be read: the kernel names the process after the file it
  // runs, and "exe" (from /proc/self/exe) is what ps, top and pgrep would show.
  char self[4096];
  const ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
  if (n > 0) {
    self[n] = '\0';
    execv(self, argv);
  }
  execv("/proc/self/exe", argv);
  // The exec failed (no /proc): go on as we are, without looping.
}

}  // namespace fieldlens::gui
