// Which mappings the window prefaults: the writable System V shared-memory ones of /proc/self/maps.
#include <gtest/gtest.h>

#include <sys/ipc.h>
#include <sys/shm.h>

#include <fstream>
#include <sstream>

#include "app/gui/shared_buffer_prefault.h"

namespace fieldlens::gui {
namespace {

TEST(SharedBufferPrefault, TakesWritableSysVMappingsOnly) {
  const char* maps =
      "55d0c8a00000-55d0c8a21000 rw-p 00000000 00:00 0                          [heap]\n"
      "7fd0183f0000-7fd018800000 rw-s 00000000 00:01 655400                     /SYSV00000000 (deleted)\n"
      "7fd018800000-7fd018900000 r--s 00000000 00:01 655401                     /SYSV00000000 (deleted)\n"
      "7fd019000000-7fd019100000 r-xp 00000000 08:01 1234                       /usr/lib/libSYSV-lookalike.so\n"
      "not a line at all\n"
      "7fd01a000000-7fd01a010000 rw-s 00000000 00:01 655402                     /SYSV0000abcd";  // no newline at the end
  const std::vector<MappedRange> found = writable_sysv_mappings(maps);
  ASSERT_EQ(found.size(), 2u);
  EXPECT_EQ(found[0].begin, 0x7fd0183f0000u);
  EXPECT_EQ(found[0].end, 0x7fd018800000u);
  EXPECT_EQ(found[1].begin, 0x7fd01a000000u);
  EXPECT_EQ(found[1].end, 0x7fd01a010000u);
  EXPECT_TRUE(writable_sysv_mappings("").empty());
}

TEST(SharedBufferPrefault, FindsARealSegmentOfThisProcess) {
  const int id = shmget(IPC_PRIVATE, 1 << 20, IPC_CREAT | 0600);
  if (id < 0) GTEST_SKIP() << "no System V shared memory here";
  void* at = shmat(id, nullptr, 0);
  shmctl(id, IPC_RMID, nullptr);  // gone once detached
  ASSERT_NE(at, reinterpret_cast<void*>(-1));
  std::ifstream file("/proc/self/maps");
  std::stringstream text;
  text << file.rdbuf();
  const auto begin = reinterpret_cast<std::uintptr_t>(at);
  bool seen = false;
  for (const MappedRange& r : writable_sysv_mappings(text.str())) seen = seen || (r.begin == begin && r.end == begin + (1 << 20));
  EXPECT_TRUE(seen) << text.str();
  { SharedBufferPrefault prefault; }  // populates it (and whatever else is there) and joins
  EXPECT_EQ(static_cast<unsigned char*>(at)[12345], 0);  // only mapped, not changed
  shmdt(at);
}

}  // namespace
}  // namespace fieldlens::gui
