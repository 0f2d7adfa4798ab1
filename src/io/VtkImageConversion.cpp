#include "io/VtkImageConversion.h"

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkMatrix3x3.h>
#include <vtkPointData.h>

#include <cmath>
#include <cstring>
#include <stdexcept>

namespace cardio {

vtkSmartPointer<vtkImageData> toVtkImage(const Volume& volume) {
  const VolumeGeometry& g = volume.geometry();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(g.dimensions[0], g.dimensions[1], g.dimensions[2]);
  image->SetSpacing(g.spacing.data());
  image->SetOrigin(g.origin.data());
  double m[9];
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m[3 * r + c] = g.direction[r][c];
  image->SetDirectionMatrix(m);
  image->AllocateScalars(VTK_SHORT, 1);
  std::memcpy(image->GetScalarPointer(), volume.data(), volume.voxelCount() * sizeof(int16_t));
  return image;
}

Volume fromVtkImage(vtkImageData* image, const std::string& source) {
  if (!image || !image->GetPointData() || !image->GetPointData()->GetScalars())
    throw std::invalid_argument(source + ": no voxel data");
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  if (scalars->GetNumberOfComponents() != 1)
    throw std::invalid_argument(source + ": expected one scalar component, got " +
                                std::to_string(scalars->GetNumberOfComponents()));
  VolumeGeometry g;
  int dims[3];
  image->GetDimensions(dims);
  double spacing[3], origin[3];
  image->GetSpacing(spacing);
  image->GetOrigin(origin);
  for (int a = 0; a < 3; ++a) {
    g.dimensions[a] = dims[a];
    g.spacing[a] = spacing[a];
    g.origin[a] = origin[a];
  }
  vtkMatrix3x3* d = image->GetDirectionMatrix();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) g.direction[r][c] = d->GetElement(r, c);
  g.validate(source);
  if (static_cast<std::size_t>(scalars->GetNumberOfTuples()) != g.voxelCount())
    throw std::invalid_argument(source + ": " + std::to_string(scalars->GetNumberOfTuples()) +
                                " voxels stored for " + g.describe());
  Volume volume(g);
  const int type = scalars->GetDataType();
  if (type == VTK_SHORT) {
    std::memcpy(volume.data(), scalars->GetVoidPointer(0), g.voxelCount() * sizeof(int16_t));
    return volume;
  }
  const bool floating = type == VTK_FLOAT || type == VTK_DOUBLE;
  if (!floating && type != VTK_CHAR && type != VTK_SIGNED_CHAR && type != VTK_UNSIGNED_CHAR &&
      type != VTK_UNSIGNED_SHORT && type != VTK_INT && type != VTK_UNSIGNED_INT)
    throw std::invalid_argument(source + ": unsupported voxel type " +
                                std::string(scalars->GetDataTypeAsString()));
  int16_t* out = volume.data();
  for (std::size_t i = 0; i < g.voxelCount(); ++i) {
    const double v = scalars->GetComponent(static_cast<vtkIdType>(i), 0);
    if (!std::isfinite(v))
      throw std::invalid_argument(source + ": voxel " + std::to_string(i) +
                                  " is NaN or infinite (refused: fix the file or mask it)");
    const double r = std::round(v);
    if (r < -32768 || r > 32767)
      throw std::invalid_argument(source + ": voxel value " + std::to_string(v) +
                                  " does not fit int16 HU");
    out[i] = static_cast<int16_t>(r);
  }
  return volume;
}

}  // namespace cardio
