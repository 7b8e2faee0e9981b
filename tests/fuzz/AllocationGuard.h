#pragma once
// In test_fuzz without AddressSanitizer, operator new refuses (std::bad_alloc) and records any
// request above kFuzzAllocationLimit, so a parser that sizes a buffer from an unchecked length
// field fails its test even when it catches the exception. Under ASan the limit is ASan's own
// (max_allocation_size_mb in the test's ASAN_OPTIONS), which aborts instead.

#include <cstddef>

namespace lps::fuzz {

// The largest refused request since the last reset; 0 when none.
std::size_t largestRefusedAllocation();
void resetRefusedAllocations();

}  // namespace lps::fuzz
