#pragma once
// Volume <-> vtkImageData. VTK images carry origin, spacing and (since 9.0) a direction matrix;
// the voxels are copied once as int16 (VTK_SHORT), never widened.
#include <string>

#include <vtkSmartPointer.h>

#include "core/Volume.h"

class vtkImageData;

namespace cardio {

// Calibration of stored values to HU, hu = stored * slope + intercept (NIfTI scl_slope/scl_inter,
// DICOM rescale).
struct VoxelRescale {
  double slope = 1.0;
  double intercept = 0.0;
  bool isIdentity() const { return slope == 1.0 && intercept == 0.0; }
};

vtkSmartPointer<vtkImageData> toVtkImage(const Volume& volume);
// Throws std::invalid_argument naming `source` if the image is not one scalar component of a
// type that converts to int16 HU without loss (short, or char/uchar/ushort/int/uint/float/double
// within range), or holds NaN/Inf when floating point: such voxels are refused, naming the voxel,
// never silently replaced (a NaN has no HU, and any stand-in would be rendered as tissue).
Volume fromVtkImage(vtkImageData* image, const std::string& source);
// One component of a multi-component image (e.g. one cardiac phase of a 4D NIfTI read with its
// time axis as components), rescaled; same refusals as fromVtkImage.
Volume fromVtkImageComponent(vtkImageData* image, int component, const std::string& source,
                             const VoxelRescale& rescale = {});

}  // namespace cardio
