#pragma once
// Where a voxel grid sits in patient space: dimensions, anisotropic spacing, origin and a 3x3
// direction matrix (LPS, columns are the i, j, k axes), as DICOM and ITK define it.
#include <array>
#include <cstddef>
#include <string>

#include "core/Vec3.h"

namespace cardio {

using Mat3 = std::array<std::array<double, 3>, 3>;  // row-major: m[row][col]

Mat3 identityMatrix();

struct VolumeGeometry {
  std::array<int, 3> dimensions{0, 0, 0};
  Vec3 spacing{1.0, 1.0, 1.0};
  Vec3 origin{0.0, 0.0, 0.0};
  Mat3 direction = identityMatrix();

  std::size_t voxelCount() const;
  // world = origin + direction * (spacing ∘ ijk)
  Vec3 voxelToWorld(const Vec3& ijk) const;
  Vec3 worldToVoxel(const Vec3& world) const;
  // Physical extent along each axis, (n - 1) * spacing: the box whose corners are voxel centres.
  Vec3 extent() const;
  bool sameAs(const VolumeGeometry& other, double tolerance = 1e-6) const;
  // Throws std::invalid_argument naming `what` when dimensions, spacing or direction are unusable.
  void validate(const std::string& what) const;
  std::string describe() const;
};

}  // namespace cardio
