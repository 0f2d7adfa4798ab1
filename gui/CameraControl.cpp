#include "CameraControl.h"

#include <vtkCamera.h>
#include <vtkMath.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <cmath>

namespace cardio {

void CameraControl::begin(Drag drag, double x, double y) {
  drag_ = drag;
  lastX_ = x;
  lastY_ = y;
}

void CameraControl::moveTo(double x, double y, int height) {
  const double dx = x - lastX_, dy = y - lastY_;
  lastX_ = x;
  lastY_ = y;
  if (height <= 0) return;
  switch (drag_) {
    case Drag::rotate:
      rotate(dx, dy, height);
      break;
    case Drag::dolly:
      // Dragging up moves closer; one viewport height is a factor of e^2.
      dolly(std::exp(-2.0 * dy / height));
      break;
    case Drag::pan:
      pan(dx, dy, height);
      break;
    case Drag::none:
      break;
  }
}

void CameraControl::wheel(double steps) { dolly(std::pow(1.1, steps)); }

void CameraControl::rotate(double dx, double dy, int height) {
  vtkCamera* camera = renderer_->GetActiveCamera();
  const double degreesPerPixel = 180.0 / height;
  camera->Azimuth(-dx * degreesPerPixel);
  camera->Elevation(dy * degreesPerPixel);
  camera->OrthogonalizeViewUp();
  renderer_->ResetCameraClippingRange();
}

void CameraControl::dolly(double factor) {
  vtkCamera* camera = renderer_->GetActiveCamera();
  if (camera->GetParallelProjection())
    camera->SetParallelScale(camera->GetParallelScale() / factor);
  else
    camera->Dolly(factor);
  renderer_->ResetCameraClippingRange();
}

void CameraControl::pan(double dx, double dy, int height) {
  vtkCamera* camera = renderer_->GetActiveCamera();
  // The focal plane is 2 * distance * tan(angle / 2) high: move the scene with the cursor.
  const double planeHeight =
      camera->GetParallelProjection()
          ? 2.0 * camera->GetParallelScale()
          : 2.0 * camera->GetDistance() *
                std::tan(vtkMath::RadiansFromDegrees(camera->GetViewAngle()) / 2.0);
  const double mmPerPixel = planeHeight / height;
  double up[3], forward[3], right[3];
  camera->GetViewUp(up);
  camera->GetDirectionOfProjection(forward);
  vtkMath::Cross(forward, up, right);
  vtkMath::Normalize(right);
  double focal[3], position[3];
  camera->GetFocalPoint(focal);
  camera->GetPosition(position);
  for (int a = 0; a < 3; ++a) {
    const double shift = mmPerPixel * (-dx * right[a] + dy * up[a]);
    focal[a] += shift;
    position[a] += shift;
  }
  camera->SetFocalPoint(focal);
  camera->SetPosition(position);
  renderer_->ResetCameraClippingRange();
}

}  // namespace cardio
