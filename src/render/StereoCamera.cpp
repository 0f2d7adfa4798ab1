#include "render/StereoCamera.h"

#include <cmath>
#include <stdexcept>

#include <vtkCamera.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>

namespace cardio {

namespace {
constexpr double kPi = 3.14159265358979323846;
}  // namespace

StereoRig StereoCamera::rig(vtkCamera* mono, double zeta, const StereoSettings& settings) {
  if (mono->GetParallelProjection())
    throw std::invalid_argument("stereo needs a perspective camera: drop ',parallel' from --view");
  MonoCamera m;
  vtkMatrix4x4* view = mono->GetViewTransformMatrix();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m.view[4 * r + c] = view->GetElement(r, c);
  m.nearDistance = mono->GetClippingRange()[0];
  m.farDistance = mono->GetClippingRange()[1];
  m.viewAngleDeg = mono->GetViewAngle();
  m.zeta = zeta;
  return settings.preset == StereoPreset::Paper
             ? StereoRig::paper(m)
             : StereoRig::physical(m, settings.physical, mono->GetDistance());
}

void StereoCamera::apply(vtkCamera* mono, const StereoRig& rig, StereoEye eye,
                         vtkCamera* eyeCamera) {
  // Field by field: the eye takes the mono camera's pose and clipping range and nothing else (the
  // renderers use no user or model transform), and its own frustum below.
  eyeCamera->SetParallelProjection(0);
  // Translate(s, 0, 0) * V is the camera moved by -s along its right vector (the first row of
  // the view rotation); the focal point moves with it, so the view axes stay parallel.
  vtkMatrix4x4* view = mono->GetViewTransformMatrix();
  const double s = rig.sceneShift(eye);
  double position[3], focal[3];
  mono->GetPosition(position);
  mono->GetFocalPoint(focal);
  for (int a = 0; a < 3; ++a) {
    position[a] -= s * view->GetElement(0, a);
    focal[a] -= s * view->GetElement(0, a);
  }
  eyeCamera->SetPosition(position);
  eyeCamera->SetFocalPoint(focal);
  eyeCamera->SetViewUp(mono->GetViewUp());
  const StereoRig::Matrix4 p = rig.projection(eye);
  vtkNew<vtkMatrix4x4> projection;
  projection->DeepCopy(p.data());
  eyeCamera->SetExplicitProjectionTransformMatrix(projection);
  eyeCamera->UseExplicitProjectionTransformMatrixOn();
  // The same frustum in vtkCamera's own terms (view angle, window centre, aspect) for VTK 9.1's
  // vtkDepthImageProcessingPass, whose camera copy carries no explicit matrix (StereoCamera.h).
  const Frustum f = rig.frustum(eye);
  const double halfWidth = 0.5 * (f.right - f.left), centre = 0.5 * (f.right + f.left);
  eyeCamera->SetClippingRange(f.nearDistance, f.farDistance);
  eyeCamera->SetViewAngle(2.0 * std::atan(f.top / f.nearDistance) * 180.0 / kPi);
  eyeCamera->SetUseHorizontalViewAngle(0);
  eyeCamera->SetWindowCenter(centre / halfWidth, 0.0);
  eyeCamera->SetExplicitAspectRatio(halfWidth / f.top);
  eyeCamera->UseExplicitAspectRatioOn();
}

vtkSmartPointer<vtkCamera> StereoCamera::eyeCamera(vtkCamera* mono, const StereoRig& rig,
                                                   StereoEye eye) {
  auto camera = vtkSmartPointer<vtkCamera>::New();
  apply(mono, rig, eye, camera);
  return camera;
}

}  // namespace cardio
