#include "io/volume/VtkImageConversion.h"

#include "io/volume/VtkImageGeometry.h"

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkMatrix3x3.h>
#include <vtkPointData.h>

#include <cmath>
#include <cstring>
#include <iostream>
#include <limits>
#include <stdexcept>

namespace cardio {

namespace {

VolumeGeometry geometryOf(vtkImageData* image, const std::string& source) {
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
  return g;
}

bool convertibleType(int type) {
  switch (type) {
    case VTK_CHAR:
    case VTK_SIGNED_CHAR:
    case VTK_UNSIGNED_CHAR:
    case VTK_SHORT:
    case VTK_UNSIGNED_SHORT:
    case VTK_INT:
    case VTK_UNSIGNED_INT:
    case VTK_FLOAT:
    case VTK_DOUBLE:
      return true;
    default:
      return false;
  }
}

std::string voxelName(const VolumeGeometry& g, std::size_t index) {
  const std::size_t nx = g.dimensions[0], ny = g.dimensions[1];
  return "voxel (" + std::to_string(index % nx) + ", " + std::to_string(index / nx % ny) + ", " +
         std::to_string(index / (nx * ny)) + ")";
}

// The lowest finite calibrated value and how many values are NaN or infinite; refuses, naming
// the first such voxel, unless `nan` says to replace them.
double lowestFinite(vtkDataArray* scalars, int component, const VoxelRescale& rescale,
                    const VolumeGeometry& g, NanPolicy nan, const std::string& source,
                    std::size_t& nonFinite) {
  double lowest = std::numeric_limits<double>::infinity();
  nonFinite = 0;
  for (std::size_t i = 0; i < g.voxelCount(); ++i) {
    const double v = scalars->GetComponent(static_cast<vtkIdType>(i), component) * rescale.slope +
                     rescale.intercept;
    if (std::isfinite(v)) {
      lowest = std::min(lowest, v);
      continue;
    }
    if (nan == NanPolicy::Refuse)
      throw std::invalid_argument(source + ": " + voxelName(g, i) +
                                  " is NaN or infinite (refused by --nan refuse: fix the file or "
                                  "mask it)");
    ++nonFinite;
  }
  if (!std::isfinite(lowest))
    throw std::invalid_argument(source + ": every voxel is NaN or infinite");
  return lowest;
}

}  // namespace

vtkSmartPointer<vtkImageData> toVtkImage(const Volume& volume) {
  const VolumeGeometry& g = volume.geometry();
  auto image = vtkSmartPointer<vtkImageData>::New();
  VtkImageGeometry::apply(image, g);
  image->AllocateScalars(VTK_SHORT, 1);
  std::memcpy(image->GetScalarPointer(), volume.data(), volume.voxelCount() * sizeof(int16_t));
  return image;
}

Volume fromVtkImage(vtkImageData* image, const std::string& source, NanPolicy nan) {
  if (image && image->GetPointData() && image->GetPointData()->GetScalars()) {
    const int components = image->GetPointData()->GetScalars()->GetNumberOfComponents();
    if (components != 1)
      throw std::invalid_argument(source + ": expected one scalar component per voxel, got " +
                                  std::to_string(components) + " (RGB, vector or complex data)");
  }
  return fromVtkImageComponent(image, 0, source, {}, nan);
}

Volume fromVtkImageComponent(vtkImageData* image, int component, const std::string& source,
                             const VoxelRescale& rescale, NanPolicy nan) {
  if (!image || !image->GetPointData() || !image->GetPointData()->GetScalars())
    throw std::invalid_argument(source + ": no voxel data");
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  if (component < 0 || component >= scalars->GetNumberOfComponents())
    throw std::invalid_argument(source + ": no component " + std::to_string(component));
  const int type = scalars->GetDataType();
  if (!convertibleType(type))
    throw std::invalid_argument(source + ": unsupported voxel type " +
                                std::string(scalars->GetDataTypeAsString()));
  const VolumeGeometry g = geometryOf(image, source);
  if (static_cast<std::size_t>(scalars->GetNumberOfTuples()) != g.voxelCount())
    throw std::invalid_argument(source + ": " + std::to_string(scalars->GetNumberOfTuples()) +
                                " voxels stored for " + g.describe());
  Volume volume(g);
  if (type == VTK_SHORT && scalars->GetNumberOfComponents() == 1 && rescale.isIdentity()) {
    std::memcpy(volume.data(), scalars->GetVoidPointer(0), g.voxelCount() * sizeof(int16_t));
    return volume;
  }
  std::size_t nonFinite = 0;
  const bool floating = type == VTK_FLOAT || type == VTK_DOUBLE;
  const double lowest =
      floating ? lowestFinite(scalars, component, rescale, g, nan, source, nonFinite) : 0.0;
  if (nonFinite > 0)
    std::cerr << "warning: " << source << ": " << nonFinite << " of " << g.voxelCount()
              << " voxels are NaN or infinite; replaced by the lowest finite value, " << lowest
              << " (--nan refuse keeps such files out)\n";
  int16_t* out = volume.data();
  for (std::size_t i = 0; i < g.voxelCount(); ++i) {
    double v = scalars->GetComponent(static_cast<vtkIdType>(i), component) * rescale.slope +
               rescale.intercept;
    if (!std::isfinite(v)) v = lowest;
    const double r = std::round(v);
    if (r < -32768 || r > 32767)
      throw std::invalid_argument(source + ": " + voxelName(g, i) + " value " + std::to_string(v) +
                                  " does not fit int16 HU");
    out[i] = static_cast<int16_t>(r);
  }
  return volume;
}

}  // namespace cardio
