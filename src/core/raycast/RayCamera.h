#pragma once
// The viewing rays of RENDERING.md from plain 4x4 maths: pixel (px, py) of a W x H image has
// NDC (2(px + 0.5)/W - 1, 2(py + 0.5)/H - 1); its ray starts at the unprojected near-plane
// point (NDC z = -1) and points at the far-plane point (z = +1). The matrix is the inverse of
// vtkCamera::GetCompositeProjectionTransformMatrix(W/H, -1, 1), row-major as vtkMatrix4x4.
#include <array>

#include "core/VolumeGeometry.h"

namespace cardio {

struct Ray {
  Vec3 origin;     // on the near plane, world mm
  Vec3 direction;  // unit length, world
  double length;   // distance from the near to the far plane along this ray, mm
};

// A parameter range [enter, exit] along a ray, in mm from its origin.
struct RayInterval {
  double enter = 0.0, exit = 0.0;
  bool empty() const { return !(exit > enter); }
};

// The index-space box rays are clipped to (RENDERING.md, Geometry): the voxel centres, [0, n-1]
// on each axis, except that an axis of one voxel spans [-0.5, 0.5], so a single slice renders
// as a slab one spacing thick.
struct IndexBox {
  Vec3 low, high;
};
IndexBox indexBox(const std::array<int, 3>& dimensions);

// Slab test against the axis-aligned box [lo, hi]; an empty interval when the ray misses
// (t is unbounded on both sides: clip it yourself).
RayInterval intersectBox(const Vec3& origin, const Vec3& direction, const Vec3& lo, const Vec3& hi);

class RayCamera {
 public:
  using Matrix4 = std::array<double, 16>;  // row-major
  // Throws std::invalid_argument for a non-positive size or a singular/non-finite matrix.
  RayCamera(const Matrix4& inverseCompositeProjection, int width, int height);

  int width() const { return width_; }
  int height() const { return height_; }
  const Matrix4& inverseProjection() const { return inverse_; }

  Vec3 unproject(double ndcX, double ndcY, double ndcZ) const;
  Ray pixelRay(int px, int py) const;
  // Distance along pixel (px, py)'s ray from the near plane to window depth `depth` in [0, 1]
  // (the OpenGL depth buffer value, NDC z = 2 depth - 1).
  double depthDistance(int px, int py, double depth) const;
  // The part of `ray` inside the volume's indexBox and in front of the near plane (t >= 0), per
  // RENDERING.md.
  static RayInterval clipToVolume(const Ray& ray, const VolumeGeometry& geometry);

 private:
  Matrix4 inverse_;
  int width_, height_;
};

}  // namespace cardio
