#pragma once
// Exact Euclidean distance transform on an anisotropic voxel grid (Felzenszwalb & Huttenlocher's
// separable lower envelope of parabolas, one pass per axis, lines in parallel): for every voxel
// of a mask, the distance in mm from its centre to the nearest voxel centre outside the mask
// (0 outside). Voxels beyond the grid do not count as outside.
#include <array>
#include <cstdint>
#include <vector>

#include "core/VolumeGeometry.h"

namespace cardio {

class DistanceTransform {
 public:
  // `mask` holds dimensions[0] * dimensions[1] * dimensions[2] values, x fastest; non-zero is
  // inside.
  static std::vector<float> compute(const std::vector<std::uint8_t>& mask,
                                    const std::array<int, 3>& dimensions, const Vec3& spacing);
};

}  // namespace cardio
