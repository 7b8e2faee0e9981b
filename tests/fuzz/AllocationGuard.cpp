#include "tests/fuzz/AllocationGuard.h"

#include <atomic>
#include <cstdlib>
#include <new>

#include "tests/fuzz/FuzzTarget.h"

#if defined(__SANITIZE_ADDRESS__)
#define LPS_FUZZ_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define LPS_FUZZ_ASAN 1
#endif
#endif

namespace lps::fuzz {
namespace {
std::atomic<std::size_t> g_refused{0};
}  // namespace

std::size_t largestRefusedAllocation() { return g_refused.load(); }
void resetRefusedAllocations() { g_refused = 0; }

}  // namespace lps::fuzz

#ifndef LPS_FUZZ_ASAN
// The replaceable global allocation functions ([new.delete]); the nothrow and array forms of
// libstdc++ call these.
void* operator new(std::size_t size) {
  if (size > lps::fuzz::kFuzzAllocationLimit) {
    std::size_t seen = lps::fuzz::g_refused.load();
    while (size > seen && !lps::fuzz::g_refused.compare_exchange_weak(seen, size)) {
    }
    throw std::bad_alloc();
  }
  for (;;) {
    if (void* p = std::malloc(size ? size : 1)) return p;
    std::new_handler handler = std::get_new_handler();
    if (!handler) throw std::bad_alloc();
    handler();
  }
}
void* operator new[](std::size_t size) { return ::operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
#endif
