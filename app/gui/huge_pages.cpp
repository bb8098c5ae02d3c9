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
  execv("/proc/self/exe", argv);
  // The exec failed (no /proc): go on as we are, without looping.
}

}  // namespace fieldlens::gui
