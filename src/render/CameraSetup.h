#pragma once
// The camera every cardio4d renderer shares for a volume: focal point at the volume centre, a
// 30 degree view angle and a distance at which the whole bounding sphere fits, turned by
// `--view azimuth,elevation,zoom`. Azimuth 0, elevation 0 is the anterior view in LPS (camera in
// front of the patient looking along +y, head up, patient's left on the image's right); the
// default 30,-20,1 is LAO 30 caudal 20, the usual cardiac overview. The clipping range is set to
// the bounding sphere, so the near plane never cuts the volume.
#include <string>

#include <vtkSmartPointer.h>

#include "core/raycast/RayCamera.h"
#include "core/VolumeGeometry.h"

class vtkCamera;

namespace cardio {

struct ViewSpec {
  double azimuth = 30.0;     // degrees about the view-up axis (positive: towards patient left)
  double elevation = -20.0;  // degrees (negative: caudal)
  double zoom = 1.0;
  bool parallel = false;

  // "az,el,zoom" or "az,el,zoom,parallel"; throws std::invalid_argument naming the bad text.
  static ViewSpec parse(const std::string& text);
};

void setupCamera(vtkCamera* camera, const VolumeGeometry& geometry, const ViewSpec& view);
vtkSmartPointer<vtkCamera> makeCamera(const VolumeGeometry& geometry, const ViewSpec& view);
// The rays of `camera` for a width x height image (inverse composite projection, RENDERING.md).
RayCamera rayCamera(vtkCamera* camera, int width, int height);

}  // namespace cardio
