// Process-wide settings a host (an executable) may choose at start-up.
// Header-only: hosts that link only the plugin API can call it. Libraries
// never do; they must not change the process's allocator behind its back.
#pragma once

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace keyanim {

// Keeps memory that was freed inside the process for reuse instead of
// handing it back to the kernel, and serves frame-sized blocks from the heap
// rather than from fresh mmap()s (glibc; a no-op elsewhere).
//
// Why: a clip's passes allocate and free frame-sized buffers continuously
// (decoded frames, masks, OpenCV temporaries), and by default glibc returns
// large blocks to the kernel at once, so every new frame touches fresh pages.
// On the 2-core VM this project is measured on, those page faults were 20-40 %
// of `keyanim silhouettes` and of plain decoding (silhouettes_bench, same run,
// with and without). The cost: the process keeps its peak heap until it exits.
inline void RetainFreedMemory() {
#if defined(__GLIBC__)
  mallopt(M_MMAP_THRESHOLD, 1 << 30);  // fixed: disables the dynamic threshold
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
#endif
}

}  // namespace keyanim
