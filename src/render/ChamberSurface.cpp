#include "render/ChamberSurface.h"

#include <vtkActor.h>
#include <vtkFloatArray.h>
#include <vtkFlyingEdges3D.h>
#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataNormals.h>
#include <vtkProperty.h>
#include <vtkWindowedSincPolyDataFilter.h>

#include <stdexcept>

namespace cardio {

ChamberSurface::ChamberSurface()
    : mapper_(vtkSmartPointer<vtkPolyDataMapper>::New()), actor_(vtkSmartPointer<vtkActor>::New()) {
  mapper_->ScalarVisibilityOff();
  actor_->SetMapper(mapper_);
  actor_->VisibilityOff();  // until there is a surface
  setColor(0.95, 0.35, 0.3);
  setOpacity(1.0);  // opaque: HWRC stops its rays at the surface (translucent geometry is not
                    // composited with the volume)
}

ChamberSurface::~ChamberSurface() = default;

vtkSmartPointer<vtkPolyData> ChamberSurface::build(const BloodPoolMask& mask,
                                                   const VolumeGeometry& geometry) {
  const auto& d = mask.dims;
  if (mask.fraction.size() != static_cast<std::size_t>(d[0]) * d[1] * d[2] || mask.fraction.empty())
    throw std::invalid_argument("chamber surface: the mask is empty or its size is wrong");
  // In voxel index space with one layer of zeros around, so the surface closes; mm come after.
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(d[0] + 2, d[1] + 2, d[2] + 2);
  image->SetOrigin(mask.lo[0] - 1, mask.lo[1] - 1, mask.lo[2] - 1);
  auto values = vtkSmartPointer<vtkFloatArray>::New();
  values->SetNumberOfValues(static_cast<vtkIdType>(d[0] + 2) * (d[1] + 2) * (d[2] + 2));
  values->Fill(0.0f);
  for (int k = 0; k < d[2]; ++k)
    for (int j = 0; j < d[1]; ++j)
      for (int i = 0; i < d[0]; ++i)
        values->SetValue((static_cast<vtkIdType>(k + 1) * (d[1] + 2) + j + 1) * (d[0] + 2) + i + 1,
                         mask.at(i, j, k));
  image->GetPointData()->SetScalars(values);
  auto contour = vtkSmartPointer<vtkFlyingEdges3D>::New();
  contour->SetInputData(image);
  contour->SetValue(0, 0.5);  // half blood: where step 4's fractions put the wall
  contour->ComputeNormalsOff();
  contour->ComputeGradientsOff();
  contour->ComputeScalarsOff();
  contour->Update();
  vtkSmartPointer<vtkPolyData> surface = contour->GetOutput();
  // Voxel index -> patient mm (spacing, direction, origin), before smoothing, so that the
  // smoothing works on true distances with anisotropic voxels.
  vtkPoints* points = surface->GetPoints();
  if (!points) return surface;
  for (vtkIdType p = 0; p < points->GetNumberOfPoints(); ++p) {
    double ijk[3];
    points->GetPoint(p, ijk);
    const Vec3 w = geometry.voxelToWorld({ijk[0], ijk[1], ijk[2]});
    points->SetPoint(p, w[0], w[1], w[2]);
  }
  auto smooth = vtkSmartPointer<vtkWindowedSincPolyDataFilter>::New();
  smooth->SetInputData(surface);
  smooth->SetNumberOfIterations(kSmoothingIterations);
  smooth->SetPassBand(kPassBand);
  smooth->NormalizeCoordinatesOn();
  smooth->FeatureEdgeSmoothingOff();
  smooth->BoundarySmoothingOff();
  auto normals = vtkSmartPointer<vtkPolyDataNormals>::New();
  normals->SetInputConnection(smooth->GetOutputPort());
  normals->ConsistencyOn();
  normals->AutoOrientNormalsOn();  // closed: outward whatever the direction matrix's handedness
  normals->SplittingOff();
  normals->Update();
  vtkSmartPointer<vtkPolyData> out = normals->GetOutput();
  return out;
}

void ChamberSurface::setSurfaces(std::vector<vtkSmartPointer<vtkPolyData>> surfaces) {
  surfaces_ = std::move(surfaces);
  shown_ = 0;
  mapper_->SetInputData(surfaces_.empty() ? vtkSmartPointer<vtkPolyData>::New() : surfaces_[0]);
}

vtkPolyData* ChamberSurface::surface(std::size_t phase) const { return surfaces_.at(phase); }

void ChamberSurface::showPhase(std::size_t phase) {
  if (phase == shown_ || phase >= surfaces_.size()) return;
  shown_ = phase;
  mapper_->SetInputData(surfaces_[phase]);
}

vtkActor* ChamberSurface::actor() const { return actor_; }

void ChamberSurface::setVisible(bool visible) {
  actor_->SetVisibility(visible && !surfaces_.empty());
}

void ChamberSurface::setOpacity(double opacity) { actor_->GetProperty()->SetOpacity(opacity); }

void ChamberSurface::setColor(double r, double g, double b) {
  actor_->GetProperty()->SetColor(r, g, b);
}

}  // namespace cardio
