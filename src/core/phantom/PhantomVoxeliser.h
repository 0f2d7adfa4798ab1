#pragma once
// Turns the phantom's ordered analytic solids into partial-volume CT values, one axial slice at
// a time. A voxel whose centre bound proves it lies inside one solid (and clear of every solid
// above it) takes that solid's value; a voxel a surface may cross is integrated over kSub x kSub
// sub-rows in y and z, each exact along x (the solids' x spans are painted in precedence order).
#include <cstddef>
#include <vector>

#include "core/phantom/PhantomSolid.h"

namespace cardio {

class PhantomVoxeliser {
 public:
  static constexpr int kSub = 4;

  // `solids` in increasing precedence. With `background`, the first `backgroundCount` solids
  // were voxelised on their own into it (one float per voxel, x fastest); it is reused wherever
  // no later solid reaches a voxel.
  PhantomVoxeliser(const std::vector<PhantomSolid>& solids, const VolumeGeometry& geometry,
                   std::size_t backgroundCount = 0, const float* background = nullptr);

  // Noise-free values of slice k: dimensions[0] * dimensions[1] values, x fastest.
  void slice(int k, float* values) const;

 private:
  struct Row;
  bool overlaps(const PhantomSolid& s, int axis, double c) const;
  double value(Row& row, double x, std::size_t index) const;
  double supersample(Row& row, std::size_t first, double x) const;
  double offset(int a, int axis) const;

  const std::vector<PhantomSolid>& solids_;
  const VolumeGeometry& geometry_;
  std::size_t backgroundCount_;
  const float* background_;
  Vec3 half_;
  double halfDiagonal_;
};

}  // namespace cardio
