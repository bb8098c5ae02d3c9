#pragma once
// glibc's malloc keeps what is freed in the process and serves blocks up to 32 MiB from its
// heaps instead of one mmap each. Mesa (llvmpipe) and ImGui allocate and free the same large
// buffers every frame, and with glibc's defaults each went back to the kernel and its pages
// were faulted in again (several ms a frame). At launch the log loader's timeline chunks
// (~240 KB each) were one mmap each, faulted 4 KB at a time (~2,000 faults for game1);
// from the heap they share its (huge) pages. The heap pad is 64 MiB, so a thread's heap starts
// with all the 64 MiB glibc gives one: here glibc advised huge pages only for the part a heap
// started with, and with a 16 MiB pad the chunks after a big .gz's text lay in a part grown
// later, faulted 4 KB at a time again (~3,000 faults; /proc/PID/smaps shows the "hg" flag
// missing there). 94444cc:BENCHMARKS.md "App: launch, 2026-12-15 13:00-14:50". Process-wide and
// idempotent: main calls it once, before any thread starts, unless the launch tuning turns it
// off (app/gui/launch_tuning.h, FIELDLENS_NO_KEEP_FREED_MEMORY=1).
namespace fieldlens::render {

void keep_freed_memory();

}  // namespace fieldlens::render
