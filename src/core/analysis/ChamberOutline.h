#pragma once
// Where a segmented chamber cuts an MPR plane: the 0.5 line of its partial-volume fractions
// (BloodPoolMask, trilinear between voxel centres) on the plane's pixel grid, by marching
// squares, as line segments in world mm. Only the pixels over the mask's box are sampled, so a
// view costs what the chamber covers of it.
#include <vector>

#include "core/analysis/BloodPoolSegmenter.h"
#include "core/mpr/ReslicePlane.h"

namespace cardio {

struct OutlineSegment {
  Vec3 a, b;
};

class ChamberOutline {
 public:
  static std::vector<OutlineSegment> onPlane(const BloodPoolMask& mask,
                                             const VolumeGeometry& geometry,
                                             const ReslicePlane& plane);
  // Trilinear fraction at a world point; 0 outside the mask's box.
  static double fractionAt(const BloodPoolMask& mask, const VolumeGeometry& geometry,
                           const Vec3& world);
};

}  // namespace cardio
