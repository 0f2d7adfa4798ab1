#include "core/mpr/LinkedCrosshair.h"

#include <cmath>
#include <stdexcept>

#include "core/Vec3.h"

namespace cardio {

namespace {

ReslicePlane namedPlane(const std::string& name) {
  return ReslicePlane::named(name, {0, 0, 0}, 1.0, 1, 1);
}

// Rodrigues: the rotation by `angle` about unit axis `k`, row-major.
LinkedCrosshair::Rotation aboutAxis(const Vec3& k, double angle) {
  const double c = std::cos(angle), s = std::sin(angle), t = 1 - c;
  return {t * k[0] * k[0] + c,        t * k[0] * k[1] - s * k[2], t * k[0] * k[2] + s * k[1],
          t * k[0] * k[1] + s * k[2], t * k[1] * k[1] + c,        t * k[1] * k[2] - s * k[0],
          t * k[0] * k[2] - s * k[1], t * k[1] * k[2] + s * k[0], t * k[2] * k[2] + c};
}

LinkedCrosshair::Rotation product(const LinkedCrosshair::Rotation& a,
                                  const LinkedCrosshair::Rotation& b) {
  LinkedCrosshair::Rotation p{};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k) p[3 * r + c] += a[3 * r + k] * b[3 * k + c];
  return p;
}

}  // namespace

Vec3 LinkedCrosshair::rotated(const Vec3& v) const {
  Vec3 out{};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out[r] += rotation_[3 * r + c] * v[c];
  return out;
}

Vec3 LinkedCrosshair::normal(const std::string& name) const {
  return rotated(namedPlane(name).normal());
}

void LinkedCrosshair::scroll(const std::string& name, double mm) {
  const Vec3 n = normal(name);
  for (int a = 0; a < 3; ++a) crosshair_[a] += mm * n[a];
}

void LinkedCrosshair::rotate(const std::string& name, double radians) {
  rotation_ = product(aboutAxis(normal(name), radians), rotation_);
}

void LinkedCrosshair::setRotation(const Rotation& r) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double d = 0;
      for (int k = 0; k < 3; ++k) d += r[3 * k + i] * r[3 * k + j];  // (R^T R)_ij
      if (!std::isfinite(d) || std::abs(d - (i == j ? 1.0 : 0.0)) > 1e-6)
        throw std::invalid_argument("crosshair rotation: the matrix is not orthonormal");
    }
  const Vec3 x{r[0], r[3], r[6]}, y{r[1], r[4], r[7]}, z{r[2], r[5], r[8]};
  if (dot(cross(x, y), z) < 0)
    throw std::invalid_argument("crosshair rotation: the matrix is a reflection (determinant -1)");
  rotation_ = r;
}

ReslicePlane LinkedCrosshair::plane(const std::string& name, const Vec3& centre, double spacing,
                                    int width, int height) const {
  const ReslicePlane base = namedPlane(name);
  const Vec3 n = rotated(base.normal());
  Vec3 up = base.up();
  const double along = dot(up, n);
  // Nearly parallel to the normal (a tilt near 90 degrees): the rotated up instead.
  if (std::abs(along) > 0.99)
    up = rotated(base.up());
  else
    for (int a = 0; a < 3; ++a) up[a] -= along * n[a];
  const double off =
      dot({centre[0] - crosshair_[0], centre[1] - crosshair_[1], centre[2] - crosshair_[2]}, n);
  const Vec3 onPlane{centre[0] - off * n[0], centre[1] - off * n[1], centre[2] - off * n[2]};
  return ReslicePlane(onPlane, cross(up, n), up, spacing, spacing, width, height);
}

}  // namespace cardio
