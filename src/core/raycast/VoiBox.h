#pragma once
// The VOI box widget's maths (issue 10: the VOI is also a box widget in the viewer), no GL: the
// box's 12 edges and 7 handles (one per face at its centre, one at the box's centre) projected
// to the screen through a world -> NDC matrix and a viewport, and a handle dragged on the
// screen turned into the world move it stands for: a face handle moves its face along the
// face's normal by the screen drag's share along the normal's screen direction (the face follows
// the cursor on that line); the centre handle moves the whole box in the plane through its
// centre parallel to the screen. The box stays inside the volume and keeps a minimum size.
#include <array>
#include <optional>

#include "core/raycast/RayCamera.h"

namespace cardio {

// A point on the screen: pixels, x right, y down (window coordinates, as the cursor's).
struct ScreenPoint {
  double x = 0, y = 0;
};

// World (mm) to the screen: a row-major 4x4 world -> NDC matrix (as vtkCamera's composite
// projection) and the viewport's rectangle on the screen.
class ScreenProjection {
 public:
  ScreenProjection(const std::array<double, 16>& worldToNdc, double x, double y, double width,
                   double height);
  // Nothing for a point behind the eye (w <= 0).
  std::optional<ScreenPoint> project(const Vec3& world) const;
  // The world point on the screen point `s` at the depth of `reference` (the plane through it
  // parallel to the screen); nothing for a singular matrix or a reference behind the eye.
  std::optional<Vec3> unprojectAtDepthOf(const ScreenPoint& s, const Vec3& reference) const;

 private:
  std::array<double, 16> m_;
  double x_, y_, width_, height_;
};

class VoiBox {
 public:
  // Handles 0..5: the faces -x, +x, -y, +y, -z, +z; 6: the centre.
  static constexpr int kHandles = 7;
  static constexpr int kCentre = 6;

  // The box [low, high] inside the volume [boundsLow, boundsHigh] (world mm), no side under
  // `minSide` mm. Throws std::invalid_argument for an empty volume, a minimum side not positive
  // or larger than the volume, or a box that is not inside the volume.
  VoiBox(const Vec3& low, const Vec3& high, const Vec3& boundsLow, const Vec3& boundsHigh,
         double minSide);

  // [low, high] clamped into the volume with sides of at least `minSide` (a box typed on the
  // command line may reach past the volume). Throws as the constructor for bad bounds.
  static VoiBox clampedInto(const Vec3& low, const Vec3& high, const Vec3& boundsLow,
                            const Vec3& boundsHigh, double minSide);

  const Vec3& low() const { return low_; }
  const Vec3& high() const { return high_; }
  // The share of the volume the box holds.
  double fraction() const;

  Vec3 handle(int index) const;
  // The 12 edges as corner pairs (world).
  std::array<std::array<Vec3, 2>, 12> edges() const;
  // The handle nearest `cursor` within `radius` pixels, or -1. Face handles win over the
  // centre where they overlap; a face seen edge-on (its handle within 3 pixels of the centre's)
  // is not picked.
  int pick(const ScreenProjection& projection, const ScreenPoint& cursor, double radius) const;

  // Face handle `face` (0..5) dragged by `delta` pixels on the screen: the face moves along its
  // normal by the world distance that brings its handle's projection along the normal's screen
  // direction by delta's component on it; clamped to the volume and the minimum size. Returns
  // the distance moved (mm, signed along the axis). A face seen edge-on (its normal along the
  // view direction) does not move.
  double dragFace(int face, const ScreenPoint& delta, const ScreenProjection& projection);
  // The whole box dragged by `delta` pixels: moved in the plane through its centre parallel to
  // the screen (the least world move whose projection is delta), size kept, then clamped inside
  // the volume. Returns the world move.
  Vec3 dragBox(const ScreenPoint& delta, const ScreenProjection& projection);

  // The box resized about its centre to hold `fraction` of the volume (every side scaled by the
  // same factor, clamped inside the volume), and moved so that its centre is at `centre`.
  void scaleTo(double fraction);
  void moveCentreTo(const Vec3& centre);

 private:
  Vec3 low_, high_, boundsLow_, boundsHigh_;
  double minSide_;
};

}  // namespace cardio
