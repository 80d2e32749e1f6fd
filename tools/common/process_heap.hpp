// How the command-line programs set up glibc's heap before they run (docs/dense-performance.md,
// "Memory"). A dense run allocates the same matrices level after level of its step search, on
// fresh worker threads each time, and every first touch of a 4 KiB page is a page fault: about
// 8 µs on the 2-core virtual machines this project runs on (measured with tools/bench's models:
// 700 of them in a 30 ms run at n = 50), about 0.2 µs on bare metal.
//
//   floquet::cli::set_up_heap({.huge_page_heap = std::size_t{64} << 20});
#pragma once

#include <cstddef>

namespace floquet::cli {

struct HeapSetup {
  // Freed blocks stay with the process instead of going back to the kernel (mmap threshold
  // 256 MiB, trim threshold 512 MiB), so that the next level reuses pages already touched.
  bool keep_freed = true;
  // Bytes by which the heap is grown at start and advised for transparent huge pages
  // (MADV_HUGEPAGE; the development machine's mode is "madvise"): one fault per 2 MiB. 0: none.
  // Needs keep_freed (else the block would be mmap'd and given back). Best effort: when the
  // memory is not there nothing is reserved; under a ulimit -v with room for it, it takes 64 MiB
  // of that room from the arenas of later worker threads (the main thread's allocations reuse
  // it). Worker threads allocate from arenas of their own, which this does not reach (one arena
  // for all threads gained 2 % more at n = 200 and cost a Mathieu chart 5 % in lock contention).
  std::size_t huge_page_heap = 0;
};

// Applies `setup` to the process (run_commands does, before the command runs). Nothing under
// AddressSanitizer or ThreadSanitizer, whose allocators ignore these settings.
void set_up_heap(const HeapSetup& setup);

}  // namespace floquet::cli
