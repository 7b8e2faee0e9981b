#pragma once
// Batch network work frees and allocates the same large tensors for every scan. By default glibc
// hands such blocks back to the kernel (mmap/munmap, heap trimming) and faults the pages in again
// for the next scan: about 15,000 page faults and a third of the CPU time per scan of the lite
// model (README, "Prediction throughput"). Keeping freed memory in the process for reuse removes
// that; the peak memory stays what it was.

namespace lps::cli {

// Call once, before the first worker thread starts (one malloc arena for all threads).
void keepFreedMemoryForReuse();

}  // namespace lps::cli
