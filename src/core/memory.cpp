#include "afpack/core/memory.h"

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <string>

#ifdef __linux__
#include <malloc.h>
#include <sys/mman.h>
#endif

namespace afpack {

void advise_huge_pages(const void* p, std::size_t bytes) {
#ifdef __linux__
  if (bytes < (8u << 20)) return;
  const std::uintptr_t page = 4096;
  const std::uintptr_t lo = (reinterpret_cast<std::uintptr_t>(p) + page - 1) & ~(page - 1);
  const std::uintptr_t hi = (reinterpret_cast<std::uintptr_t>(p) + bytes) & ~(page - 1);
  if (hi > lo) madvise(reinterpret_cast<void*>(lo), hi - lo, MADV_HUGEPAGE);
#else
  (void)p;
  (void)bytes;
#endif
}

void keep_freed_memory() {
#if defined(__linux__) && defined(__GLIBC__)
  // Stages (pack, verify, mesh) each allocate and free arrays of tens of MB; by default
  // glibc returns them to the kernel and the next stage faults every page in again
  // (measured: half of the mesh stage's time at 1e6 particles on this VM). Keep them.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);  // glibc's maximum
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  mallopt(M_TOP_PAD, 64 << 20);
#endif
}

long peak_rss_bytes() {
  std::ifstream in("/proc/self/status");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("VmHWM:", 0) == 0) return std::atol(line.c_str() + 6) * 1024;
  return -1;
}

}  // namespace afpack
