#pragma once
// The three linked MPR planes of the workstation (axial, coronal, sagittal) from one crosshair
// point (world LPS mm) and one rotation R. Every plane passes through the crosshair; its normal is
// R times its named plane's normal (docs/MPR.md), so the three normals stay orthogonal however the
// planes are tilted (double-oblique). Rotating a view's crosshair lines about that view's normal
// turns R about that normal: the view itself keeps its orientation and the other two tilt.
// In-plane axes: up is the named plane's up made orthogonal to the tilted normal (R times it where
// the two are nearly parallel), right = up x normal, so a view does not spin on screen while the
// other views are rotated.
#include <array>
#include <string>

#include "core/mpr/ReslicePlane.h"
#include "core/VolumeGeometry.h"

namespace cardio {

class LinkedCrosshair {
 public:
  using Rotation = std::array<double, 9>;  // row-major

  explicit LinkedCrosshair(const Vec3& crosshair = {0, 0, 0}) : crosshair_(crosshair) {}

  const Vec3& crosshair() const { return crosshair_; }
  // A click: the crosshair moves to `world` and every plane passes through it.
  void moveTo(const Vec3& world) { crosshair_ = world; }
  // Scrolls view `name`'s plane by `mm` along its normal (the crosshair moves with it).
  void scroll(const std::string& name, double mm);

  // Turns the planes by `radians` about view `name`'s normal, counter-clockwise as seen in that
  // view (the normal points towards the viewer).
  void rotate(const std::string& name, double radians);
  // Back to the axis-aligned planes (the crosshair stays).
  void reset() { rotation_ = {1, 0, 0, 0, 1, 0, 0, 0, 1}; }
  const Rotation& rotation() const { return rotation_; }
  // Throws std::invalid_argument unless `r` is a rotation (orthonormal, determinant +1) to 1e-6.
  void setRotation(const Rotation& r);

  // View `name`'s normal ("axial", "coronal" or "sagittal"; else std::invalid_argument).
  Vec3 normal(const std::string& name) const;
  // View `name`'s plane through the crosshair, centred on `centre` moved onto the plane along
  // the normal (each view keeps its field of view while the crosshair moves).
  ReslicePlane plane(const std::string& name, const Vec3& centre, double spacing, int width,
                     int height) const;

 private:
  Vec3 rotated(const Vec3& v) const;

  Vec3 crosshair_;
  Rotation rotation_{1, 0, 0, 0, 1, 0, 0, 0, 1};
};

}  // namespace cardio
