#include "app/render/keep_freed_memory.h"

#include <malloc.h>

namespace fieldlens::render {

void keep_freed_memory() {
  static const bool once = [] {
    mallopt(M_TRIM_THRESHOLD, 256 << 20);
    mallopt(M_TOP_PAD, 64 << 20);
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
    return true;
  }();
  (void)once;
}

}  // namespace fieldlens::render
