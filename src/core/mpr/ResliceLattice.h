#pragma once
// Where the samples of a reslice fall in the volume's continuous voxel index space: sample s of
// pixel (x, y) is at origin + x stepX + y stepY + s stepSample. A thick slab has `samples`
// samples spread evenly over [-thickness/2, +thickness/2] along the normal, at most half the
// smallest voxel spacing apart (so no voxel is skipped); a thin plane has one, on the plane.
// The CPU Reslicer and the GLSL reslice both walk this lattice, so they sample the same points.
#include "core/mpr/ReslicePlane.h"
#include "core/mpr/SlabMode.h"
#include "core/VolumeGeometry.h"

namespace cardio {

struct ResliceLattice {
  Vec3 origin{0, 0, 0}, stepX{0, 0, 0}, stepY{0, 0, 0}, stepSample{0, 0, 0};
  int samples = 1;
  double sampleSpacingMm = 0;  // distance between slab samples (0 for one sample)

  // Throws std::invalid_argument for a negative or non-finite thickness, or a projection mode
  // with no thickness.
  static ResliceLattice build(const VolumeGeometry& geometry, const ReslicePlane& plane,
                              double slabMm, SlabMode mode);
  Vec3 at(int x, int y, int s) const {
    return {origin[0] + x * stepX[0] + y * stepY[0] + s * stepSample[0],
            origin[1] + x * stepX[1] + y * stepY[1] + s * stepSample[1],
            origin[2] + x * stepX[2] + y * stepY[2] + s * stepSample[2]};
  }
};

}  // namespace cardio
