#pragma once
// A multiplanar reformat plane in world (LPS) millimetres: its centre, the in-plane axes `right`
// and `up` (unit, orthogonal: where screen right and screen up point in the patient), the pixel
// spacing along each, and the size in pixels. The normal is right x up and points towards the
// viewer. Pixel (x, y) has its centre at
//     centre + (x - (width - 1) / 2) * spacingX * right + (y - (height - 1) / 2) * spacingY * up
// with y = 0 the bottom row (as RgbaImage), so the centre falls on a pixel centre for odd sizes
// and between pixels for even ones.
//
// The named planes follow the radiological display convention (docs/MPR.md):
//   axial     seen from the feet:   patient's left on screen right, anterior up   (normal -S)
//   coronal   seen from the front:  patient's left on screen right, superior up   (normal +A)
//   sagittal  seen from the left:   anterior on screen left, superior up          (normal +L)
// An oblique plane takes the named plane whose normal is nearest its own (its normal flipped
// into that plane's hemisphere) and tilts it: up is that plane's up made orthogonal to the new
// normal, right = up x normal. So an oblique plane with an axis normal is the named plane.
#include <string>

#include "core/VolumeGeometry.h"

namespace cardio {

class ReslicePlane {
 public:
  // `up` is made orthogonal to `right` (Gram-Schmidt) and both normalised. Throws
  // std::invalid_argument when an axis is zero, not finite or the two are parallel, or when a
  // spacing or side is not positive.
  ReslicePlane(const Vec3& centre, const Vec3& right, const Vec3& up, double spacingX,
               double spacingY, int width, int height);

  static ReslicePlane axial(const Vec3& centre, double spacing, int width, int height);
  static ReslicePlane coronal(const Vec3& centre, double spacing, int width, int height);
  static ReslicePlane sagittal(const Vec3& centre, double spacing, int width, int height);
  // Throws std::invalid_argument for a zero or non-finite normal.
  static ReslicePlane oblique(const Vec3& centre, const Vec3& normal, double spacing, int width,
                              int height);
  // "axial", "coronal" or "sagittal"; throws std::invalid_argument otherwise.
  static ReslicePlane named(const std::string& name, const Vec3& centre, double spacing, int width,
                            int height);

  const Vec3& centre() const { return centre_; }
  const Vec3& right() const { return right_; }
  const Vec3& up() const { return up_; }
  Vec3 normal() const;
  double spacingX() const { return spacingX_; }
  double spacingY() const { return spacingY_; }
  int width() const { return width_; }
  int height() const { return height_; }
  // World position of pixel (x, y) (fractional allowed), offset by `depth` mm along the normal.
  Vec3 pixelCentre(double x, double y, double depth = 0.0) const;
  std::string describe() const;

 private:
  Vec3 centre_, right_, up_;
  double spacingX_, spacingY_;
  int width_, height_;
};

}  // namespace cardio
