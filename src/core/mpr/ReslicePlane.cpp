#include "core/mpr/ReslicePlane.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/Vec3.h"

namespace cardio {

namespace {

Vec3 unit(const Vec3& a, const char* what) {
  const double n = std::sqrt(dot(a, a));
  if (!(n > 1e-9) || !std::isfinite(n))
    throw std::invalid_argument(std::string("reslice plane: the ") + what +
                                " is zero or not finite");
  return scale(a, 1.0 / n);
}

// The named planes' (right, up) in LPS: x = patient's left, y = posterior, z = superior.
constexpr Vec3 kLeft{1, 0, 0}, kAnterior{0, -1, 0}, kSuperior{0, 0, 1}, kPosterior{0, 1, 0};

}  // namespace

ReslicePlane::ReslicePlane(const Vec3& centre, const Vec3& right, const Vec3& up, double spacingX,
                           double spacingY, int width, int height)
    : centre_(centre), spacingX_(spacingX), spacingY_(spacingY), width_(width), height_(height) {
  for (double c : centre)
    if (!std::isfinite(c)) throw std::invalid_argument("reslice plane: the centre is not finite");
  right_ = unit(right, "right axis");
  const Vec3 u = unit(up, "up axis");
  up_ = unit(sub(u, scale(right_, dot(u, right_))), "up axis (parallel to right)");
  if (!(spacingX > 0 && spacingY > 0) || !std::isfinite(spacingX) || !std::isfinite(spacingY))
    throw std::invalid_argument("reslice plane: pixel spacing must be positive");
  if (width <= 0 || height <= 0)
    throw std::invalid_argument("reslice plane: size must be positive, got " +
                                std::to_string(width) + "x" + std::to_string(height));
}

ReslicePlane ReslicePlane::axial(const Vec3& centre, double spacing, int width, int height) {
  return {centre, kLeft, kAnterior, spacing, spacing, width, height};
}
ReslicePlane ReslicePlane::coronal(const Vec3& centre, double spacing, int width, int height) {
  return {centre, kLeft, kSuperior, spacing, spacing, width, height};
}
ReslicePlane ReslicePlane::sagittal(const Vec3& centre, double spacing, int width, int height) {
  return {centre, kPosterior, kSuperior, spacing, spacing, width, height};
}

ReslicePlane ReslicePlane::named(const std::string& name, const Vec3& centre, double spacing,
                                 int width, int height) {
  if (name == "axial") return axial(centre, spacing, width, height);
  if (name == "coronal") return coronal(centre, spacing, width, height);
  if (name == "sagittal") return sagittal(centre, spacing, width, height);
  throw std::invalid_argument("unknown plane '" + name + "' (known: axial, coronal, sagittal)");
}

ReslicePlane ReslicePlane::oblique(const Vec3& centre, const Vec3& normal, double spacing,
                                   int width, int height) {
  Vec3 n = unit(normal, "normal");
  // The named plane nearest in orientation: its normal is the axis n leans on most.
  const ReslicePlane named[3] = {sagittal(centre, spacing, 1, 1), coronal(centre, spacing, 1, 1),
                                 axial(centre, spacing, 1, 1)};
  int axis = 0;
  for (int a = 1; a < 3; ++a)
    if (std::abs(n[a]) > std::abs(n[axis])) axis = a;
  const ReslicePlane& base = named[axis];
  if (dot(n, base.normal()) < 0) n = scale(n, -1.0);
  const Vec3 up = unit(sub(base.up(), scale(n, dot(base.up(), n))), "up axis");
  return {centre, cross(up, n), up, spacing, spacing, width, height};
}

Vec3 ReslicePlane::normal() const { return cross(right_, up_); }

Vec3 ReslicePlane::pixelCentre(double x, double y, double depth) const {
  const double a = (x - 0.5 * (width_ - 1)) * spacingX_, b = (y - 0.5 * (height_ - 1)) * spacingY_;
  const Vec3 n = normal();
  Vec3 p;
  for (int c = 0; c < 3; ++c) p[c] = centre_[c] + a * right_[c] + b * up_[c] + depth * n[c];
  return p;
}

std::string ReslicePlane::describe() const {
  std::ostringstream out;
  const Vec3 n = normal();
  out << width_ << "x" << height_ << " px of " << spacingX_ << "x" << spacingY_ << " mm at ("
      << centre_[0] << ", " << centre_[1] << ", " << centre_[2] << ") mm, normal (" << n[0] << ", "
      << n[1] << ", " << n[2] << ")";
  return out.str();
}

}  // namespace cardio
