#include "process_heap.hpp"

#include <malloc.h>
#include <sys/mman.h>

#include <cstdint>
#include <cstdlib>

namespace floquet::cli {
namespace {

constexpr std::uintptr_t huge_page = std::uintptr_t{2} << 20;

// Grows the heap by `bytes` (one block below the mmap threshold, so it comes from the heap and
// stays there when freed) and advises the 2 MiB-aligned part of it for huge pages. The heap's
// later growth is a new mapping without the advice, hence the size given up front.
void reserve_huge_page_heap(std::size_t bytes) {
  void* block = std::malloc(bytes);
  if (block == nullptr) return;
  const auto start = reinterpret_cast<std::uintptr_t>(block);
  const std::uintptr_t begin = (start + huge_page - 1) & ~(huge_page - 1);
  const std::uintptr_t end = (start + bytes) & ~(huge_page - 1);
  if (end > begin) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
  std::free(block);
}

}  // namespace

void set_up_heap(const HeapSetup& setup) {
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  (void)setup;  // the sanitizers' allocators ignore mallopt, and would quarantine the reserve
#else
  if (!setup.keep_freed) return;
  // glibc before 2.35 refuses a threshold above 32 MiB; then neither the trim threshold (which
  // would freeze the mmap threshold at its 128 KiB start) nor the reserve (which would be mmap'd
  // and unmapped again) is set.
  if (::mallopt(M_MMAP_THRESHOLD, 256 << 20) != 1) return;
  ::mallopt(M_TRIM_THRESHOLD, 512 << 20);
  if (setup.huge_page_heap > 0) reserve_huge_page_heap(setup.huge_page_heap);
#endif
}

}  // namespace floquet::cli
