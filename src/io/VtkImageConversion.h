#pragma once
// Volume <-> vtkImageData. VTK images carry origin, spacing and (since 9.0) a direction matrix;
// the voxels are copied once as int16 (VTK_SHORT), never widened.
#include <vtkSmartPointer.h>

#include "core/Volume.h"

class vtkImageData;

namespace cardio {

vtkSmartPointer<vtkImageData> toVtkImage(const Volume& volume);
// Throws std::invalid_argument naming `source` if the image is not one scalar component of a
// type that converts to int16 HU without loss (short, or char/uchar/ushort within range), or
// holds NaN/Inf when floating point (refused, never silently replaced).
Volume fromVtkImage(vtkImageData* image, const std::string& source);

}  // namespace cardio
