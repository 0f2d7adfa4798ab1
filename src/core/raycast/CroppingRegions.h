#pragma once
// VTK's cropping (vtkVolumeMapper::SetCroppingRegionPlanes / SetCroppingRegionFlags) as plain
// geometry: two planes per data axis (xmin, xmax, ymin, ymax, zmin, zmax, in the volume's data
// coordinates origin + direction * spacing * index, so an oblique volume is cut by axis-aligned
// data planes) divide space into 27 regions; region (rx, ry, rz), each 0 below the lower plane,
// 1 between the planes, 2 above the upper one, is kept when bit rx + 3 ry + 9 rz of the flags is
// set (VTK's numbering: for the identity direction region 0 holds voxel (0, 0, 0)).
// A ray is cut at every plane it crosses, so each piece lies in one region and the kept pieces
// are composited with exact boundaries (docs/RENDERING.md, Cropping). HWRC's
// shaders/cropping.glsl is the same computation in GLSL.
#include <array>

#include "core/VolumeGeometry.h"

namespace cardio {

class CroppingRegions {
 public:
  // vtkVolumeMapper's presets (VTK_CROP_SUBVOLUME, ...).
  static constexpr int kSubVolume = 0x0002000;
  static constexpr int kFence = 0x2ebfeba;
  static constexpr int kInvertedFence = 0x5140145;
  static constexpr int kCross = 0x0417410;
  static constexpr int kInvertedCross = 0x7be8bef;
  static constexpr int kAllRegions = 0x7ffffff;
  // A line crosses 6 planes at most: 7 pieces, of which at most 4 are kept and not adjacent.
  static constexpr int kMaxIntervals = 4;

  struct Interval {
    double enter = 0.0, exit = 0.0;
  };
  using Intervals = std::array<Interval, kMaxIntervals>;

  // Each plane pair may come in either order. Throws std::invalid_argument for a non-finite
  // plane or flags outside the 27 region bits.
  CroppingRegions(const std::array<double, 6>& planes, int flags);

  // The region (0..26) of a data point and whether it is kept.
  int region(const Vec3& data) const;
  bool keeps(const Vec3& data) const { return (flags_ >> region(data)) & 1; }
  // Whether the kept regions form one box of regions (subvolume, a slab, a corner, none): then
  // every line meets them in one interval.
  bool isBox() const;
  // The kept pieces of origin + t * direction (data coordinates) for t in [enter, exit], in
  // order, adjacent pieces merged; returns how many were written to `out`.
  int keptIntervals(const Vec3& origin, const Vec3& direction, double enter, double exit,
                    Intervals& out) const;

  const Vec3& low() const { return low_; }
  const Vec3& high() const { return high_; }
  int flags() const { return flags_; }

 private:
  Vec3 low_, high_;
  int flags_;
};

}  // namespace cardio
