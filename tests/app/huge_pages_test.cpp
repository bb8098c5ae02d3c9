// When the window's process starts itself again with glibc's huge pages for malloc.
#include <gtest/gtest.h>

#include "app/gui/huge_pages.h"

namespace fieldlens::gui {
namespace {

TEST(HugePages, AddsTheTunableWhenTheKernelTakesAdvice) {
  EXPECT_EQ(tunables_with_huge_pages(nullptr, "always [madvise] never\n"), "glibc.malloc.hugetlb=1");
  EXPECT_EQ(tunables_with_huge_pages("", "[always] madvise never\n"), "glibc.malloc.hugetlb=1");
  // The user's other tunables are kept.
  EXPECT_EQ(tunables_with_huge_pages("glibc.malloc.arena_max=2", "always [madvise] never"),
            "glibc.malloc.arena_max=2:glibc.malloc.hugetlb=1");
}

TEST(HugePages, NoRestartWhenSetAlreadyOrNothingToGain) {
  // Set by the first start (no loop), or by the user (hugetlb=0 keeps 4 KB pages).
  EXPECT_FALSE(tunables_with_huge_pages("glibc.malloc.hugetlb=1", "always [madvise] never"));
  EXPECT_FALSE(tunables_with_huge_pages("glibc.malloc.arena_max=2:glibc.malloc.hugetlb=0", "always [madvise] never"));
  // THP off, or no such file (not Linux, no sysfs).
  EXPECT_FALSE(tunables_with_huge_pages(nullptr, "always madvise [never]\n"));
  EXPECT_FALSE(tunables_with_huge_pages(nullptr, ""));
}

}  // namespace
}  // namespace fieldlens::gui
