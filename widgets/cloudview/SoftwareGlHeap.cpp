#include "widgets/cloudview/SoftwareGlHeap.h"

#include <mutex>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace lps {

void keepFreedHeapBetweenFrames() {
#if defined(__GLIBC__)
  static std::once_flag once;
  std::call_once(once, [] {
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
    mallopt(M_TRIM_THRESHOLD, 64 << 20);
  });
#endif
}

}  // namespace lps
