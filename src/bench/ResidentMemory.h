#pragma once
// The process's resident memory, read from /proc/self/statm. On a CPU rasteriser (Mesa
// llvmpipe) textures and mapper state live in host memory, so the growth of this number across
// a run is a measurement of what an idiom keeps "on the GPU" (plus its window's buffers).
#include <cstddef>

namespace cardio {

// Bytes resident now; 0 where /proc/self/statm cannot be read (not Linux).
std::size_t residentBytes();

}  // namespace cardio
