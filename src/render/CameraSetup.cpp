#include "render/CameraSetup.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <vtkCamera.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>

namespace cardio {

namespace {
constexpr double kViewAngleDeg = 30.0;
constexpr double kPi = 3.14159265358979323846;
}  // namespace

ViewSpec ViewSpec::parse(const std::string& text) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  for (std::string part; std::getline(in, part, ',');) parts.push_back(part);
  const auto bad = [&](const std::string& why) {
    return std::invalid_argument("bad --view '" + text + "': " + why +
                                 " (expected azimuth,elevation,zoom[,parallel])");
  };
  if (parts.size() != 3 && parts.size() != 4) throw bad("wrong number of values");
  ViewSpec v;
  double* fields[3] = {&v.azimuth, &v.elevation, &v.zoom};
  for (int i = 0; i < 3; ++i) {
    std::size_t used = 0;
    try {
      *fields[i] = std::stod(parts[i], &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != parts[i].size() || !std::isfinite(*fields[i]))
      throw bad("'" + parts[i] + "' is not a number");
  }
  if (!(v.zoom > 0)) throw bad("zoom must be positive");
  if (parts.size() == 4) {
    if (parts[3] != "parallel") throw bad("fourth value must be 'parallel'");
    v.parallel = true;
  }
  return v;
}

void setupCamera(vtkCamera* camera, const VolumeGeometry& g, const ViewSpec& view) {
  const Vec3 centre = g.voxelToWorld(
      {0.5 * (g.dimensions[0] - 1), 0.5 * (g.dimensions[1] - 1), 0.5 * (g.dimensions[2] - 1)});
  const Vec3 e = g.extent();
  // Half the box diagonal; at least half a voxel so a degenerate box still has a view.
  const double radius = std::max(0.5 * std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]),
                                 0.5 * std::min({g.spacing[0], g.spacing[1], g.spacing[2]}));
  const double distance = radius / std::sin(0.5 * kViewAngleDeg * kPi / 180.0);
  camera->SetViewAngle(kViewAngleDeg);
  camera->SetFocalPoint(centre[0], centre[1], centre[2]);
  camera->SetPosition(centre[0], centre[1] - distance, centre[2]);  // anterior, LPS
  camera->SetViewUp(0, 0, 1);                                       // superior
  camera->Azimuth(view.azimuth);
  camera->Elevation(view.elevation);
  camera->OrthogonalizeViewUp();
  camera->SetParallelProjection(view.parallel ? 1 : 0);
  camera->SetParallelScale(radius);
  camera->Zoom(view.zoom);
  camera->SetClippingRange(0.99 * (distance - radius), 1.01 * (distance + radius));
}

vtkSmartPointer<vtkCamera> makeCamera(const VolumeGeometry& geometry, const ViewSpec& view) {
  auto camera = vtkSmartPointer<vtkCamera>::New();
  setupCamera(camera, geometry, view);
  return camera;
}

RayCamera rayCamera(vtkCamera* camera, int width, int height) {
  if (width <= 0 || height <= 0) throw std::invalid_argument("camera: image size must be positive");
  vtkNew<vtkMatrix4x4> inverse;
  inverse->DeepCopy(
      camera->GetCompositeProjectionTransformMatrix(double(width) / height, -1.0, 1.0));
  inverse->Invert();
  RayCamera::Matrix4 m;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m[4 * r + c] = inverse->GetElement(r, c);
  return RayCamera(m, width, height);
}

}  // namespace cardio
