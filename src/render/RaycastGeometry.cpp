#include "render/RaycastGeometry.h"

#include <vtkImageData.h>
#include <vtkMatrix3x3.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkVolume.h>

#include <algorithm>
#include <limits>

#include "core/raycast/RayCamera.h"

namespace cardio {

namespace {
// index -> data: origin + direction * spacing * (index + extent start).
void indexToDataMatrix(vtkImageData* image, vtkMatrix4x4* out) {
  const double* origin = image->GetOrigin();
  const double* spacing = image->GetSpacing();
  const int* extent = image->GetExtent();
  vtkMatrix3x3* direction = image->GetDirectionMatrix();
  out->Identity();
  for (int r = 0; r < 3; ++r) {
    double t = origin[r];
    for (int c = 0; c < 3; ++c) {
      const double m = direction->GetElement(r, c) * spacing[c];
      out->SetElement(r, c, m);
      t += m * extent[2 * c];
    }
    out->SetElement(r, 3, t);
  }
}
}  // namespace

RaycastGeometry::RaycastGeometry(vtkImageData* image, vtkVolume* prop) {
  vtkNew<vtkMatrix4x4> data;
  indexToDataMatrix(image, data);
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) indexToData_[4 * r + c] = data->GetElement(r, c);
  vtkNew<vtkMatrix4x4> world;
  if (prop)
    vtkMatrix4x4::Multiply4x4(prop->GetMatrix(), data, world);
  else
    world->DeepCopy(data);
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) indexToWorld_[4 * r + c] = world->GetElement(r, c);
  image->GetDimensions(dimensions_.data());
  const double* spacing = image->GetSpacing();
  smallestSpacing_ = std::min({spacing[0], spacing[1], spacing[2]});
}

RaycastGeometry::Matrix4 RaycastGeometry::worldToIndex() const {
  Matrix4 inverse;
  vtkMatrix4x4::Invert(indexToWorld_.data(), inverse.data());
  return inverse;
}

void RaycastGeometry::dataBounds(vtkImageData* image, double bounds[6]) {
  vtkNew<vtkMatrix4x4> m;
  indexToDataMatrix(image, m);
  int dims[3];
  image->GetDimensions(dims);
  for (int a = 0; a < 3; ++a) {
    bounds[2 * a] = std::numeric_limits<double>::max();
    bounds[2 * a + 1] = std::numeric_limits<double>::lowest();
  }
  for (int corner = 0; corner < 8; ++corner) {
    const double index[4] = {corner & 1 ? dims[0] - 1.0 : 0.0, corner & 2 ? dims[1] - 1.0 : 0.0,
                             corner & 4 ? dims[2] - 1.0 : 0.0, 1.0};
    double p[4];
    m->MultiplyPoint(index, p);
    for (int a = 0; a < 3; ++a) {
      bounds[2 * a] = std::min(bounds[2 * a], p[a]);
      bounds[2 * a + 1] = std::max(bounds[2 * a + 1], p[a]);
    }
  }
}

void RaycastGeometry::box(double low[3], double high[3]) const {
  const IndexBox whole = indexBox(dimensions_);
  for (int a = 0; a < 3; ++a) {
    low[a] = whole.low[a];
    high[a] = whole.high[a];
  }
}

}  // namespace cardio
