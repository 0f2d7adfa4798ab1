#pragma once
// Puts a VolumeGeometry on a vtkImageData: dimensions, spacing, origin and direction matrix.
// The readers set it once the voxels are in: VTK 9.1's MetaImage reader drops the direction,
// NRRD voxels come from our own parser, and NIfTI's geometry is converted from RAS.
#include "core/VolumeGeometry.h"

class vtkImageData;

namespace cardio {

class VtkImageGeometry {
 public:
  static void apply(vtkImageData* image, const VolumeGeometry& geometry);
};

}  // namespace cardio
