#pragma once
// Mesa's software rasteriser (llvmpipe) takes the memory it bins a frame's primitives into (some
// tens of MB for a 124k-point cloud) from the heap and frees it when the frame is drawn. With
// glibc's default trim threshold the freed top of the heap goes back to the kernel after every
// frame and the next frame faults it in again page by page: about two thirds of the CPU of a
// full-cloud camera frame (147 ms -> 43 ms CPU per frame of the view alone, bench_cloud_view).

namespace lps {

// Keeps up to 64 MB of freed heap in the process and serves allocations below 32 MB from the
// heap (the most glibc's own adaptive threshold would reach). Safe to call more than once; does
// nothing outside glibc.
void keepFreedHeapBetweenFrames();

}  // namespace lps
