#include "io/volume/VtkImageGeometry.h"

#include <vtkImageData.h>

namespace cardio {

void VtkImageGeometry::apply(vtkImageData* image, const VolumeGeometry& g) {
  image->SetDimensions(g.dimensions[0], g.dimensions[1], g.dimensions[2]);
  image->SetSpacing(g.spacing.data());
  image->SetOrigin(g.origin.data());
  double m[9];
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m[3 * r + c] = g.direction[r][c];
  image->SetDirectionMatrix(m);
}

}  // namespace cardio
