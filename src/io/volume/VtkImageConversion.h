#pragma once
// Volume <-> vtkImageData. VTK images carry origin, spacing and (since 9.0) a direction matrix;
// the voxels are copied once as int16 (VTK_SHORT), never widened.
#include <string>

#include <vtkSmartPointer.h>

#include "core/Volume.h"
#include "io/volume/NanPolicy.h"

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
// within range). NaN/Inf voxels of a floating-point image take the lowest finite value of the
// image, with a warning on stderr that counts them (NanPolicy::Replace), or are refused naming
// the first one (NanPolicy::Refuse); an image with no finite voxel is refused either way.
Volume fromVtkImage(vtkImageData* image, const std::string& source,
                    NanPolicy nan = NanPolicy::Replace);
// One component of a multi-component image (e.g. one cardiac phase of a 4D NIfTI read with its
// time axis as components), rescaled; same rules as fromVtkImage.
Volume fromVtkImageComponent(vtkImageData* image, int component, const std::string& source,
                             const VoxelRescale& rescale = {}, NanPolicy nan = NanPolicy::Replace);

}  // namespace cardio
