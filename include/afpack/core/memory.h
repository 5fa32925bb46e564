// Memory advice for the large arrays a packing fills front to back.
#pragma once
#include <cstddef>

namespace afpack {

/// Asks the kernel for transparent huge pages on [p, p + bytes) when it is at least
/// 8 MB: ~500 page faults per MB become ~1. Advice only; a no-op where unsupported.
void advise_huge_pages(const void* p, std::size_t bytes);

/// For a batch process: freed memory stays with the process for the next stage instead
/// of being returned to the kernel and faulted in again. glibc only; a no-op elsewhere.
void keep_freed_memory();

/// The process's peak resident set so far (Linux VmHWM), in bytes; -1 where unknown.
long peak_rss_bytes();

}  // namespace afpack
