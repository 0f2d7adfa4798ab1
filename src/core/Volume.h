#pragma once
// One 3D CT volume at native precision: int16 Hounsfield units, x fastest, then y, then z.
#include <cstdint>
#include <utility>
#include <vector>

#include "core/VolumeGeometry.h"

namespace cardio {

class Volume {
 public:
  Volume() = default;
  // Allocates dimensions' voxels filled with `fill` (air by default).
  explicit Volume(const VolumeGeometry& geometry, int16_t fill = -1000);

  const VolumeGeometry& geometry() const { return geometry_; }
  const std::array<int, 3>& dimensions() const { return geometry_.dimensions; }
  const Vec3& spacing() const { return geometry_.spacing; }
  std::size_t voxelCount() const { return voxels_.size(); }

  int16_t* data() { return voxels_.data(); }
  const int16_t* data() const { return voxels_.data(); }
  std::size_t index(int i, int j, int k) const {
    return (static_cast<std::size_t>(k) * geometry_.dimensions[1] + j) * geometry_.dimensions[0] +
           i;
  }
  int16_t at(int i, int j, int k) const { return voxels_[index(i, j, k)]; }
  int16_t& at(int i, int j, int k) { return voxels_[index(i, j, k)]; }

  // Trilinear value at continuous voxel coordinates, clamped to the grid (edge voxels extend).
  double sample(double i, double j, double k) const;
  std::pair<int16_t, int16_t> range() const;

 private:
  VolumeGeometry geometry_;
  std::vector<int16_t> voxels_;
};

}  // namespace cardio
