#pragma once
// The stereo rig (core/raycast/StereoRig) applied to a vtkCamera, so every mapper renders each eye
// through the same camera path as a mono frame: the eye camera is the mono camera moved sideways
// by the eye offset along its right vector (parallel view axes: position and focal point move
// together, no toe-in) with the eye's asymmetric frustum as an explicit projection matrix
// (vtkCamera::SetExplicitProjectionTransformMatrix). Its view matrix is StereoRig::view and its
// projection StereoRig::projection, so RayCamera's unprojection (RENDERING.md) sees exactly the
// rig's frustum. The same frustum is also set in vtkCamera's own terms (view angle, window
// centre), because VTK 9.1's vtkDepthImageProcessingPass (under the vtkFramebufferPass of HWRC's
// and 3DTM's float target) draws with a DeepCopy of the camera that drops the explicit matrix
// and the explicit aspect: so an eye image must have the aspect the rig was made for.
#include <vtkSmartPointer.h>

#include "core/raycast/StereoRig.h"

class vtkCamera;

namespace cardio {

struct StereoSettings {
  StereoPreset preset = StereoPreset::Physical;
  PhysicalStereo physical;  // eye separation and focal distance (physical preset)
};

class StereoCamera {
 public:
  // The rig of mono camera `mono` on a display of aspect `zeta` = h / w. Throws
  // std::invalid_argument for a parallel-projection camera (stereo needs a perspective) and what
  // StereoRig throws.
  static StereoRig rig(vtkCamera* mono, double zeta, const StereoSettings& settings);
  // Makes `eyeCamera` the `eye` of `rig` built from `mono` (which is unchanged); `eyeCamera` may
  // be reused from frame to frame.
  static void apply(vtkCamera* mono, const StereoRig& rig, StereoEye eye, vtkCamera* eyeCamera);
  static vtkSmartPointer<vtkCamera> eyeCamera(vtkCamera* mono, const StereoRig& rig, StereoEye eye);
};

}  // namespace cardio
