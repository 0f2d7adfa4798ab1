#pragma once
// One analytic solid of the heart phantom with one CT value: an ellipsoid (optionally clipped by
// half-spaces and hollowed by a smaller coaxial ellipsoid), a capsule or a flat-capped cylinder.
// bound() is a conservative signed distance (its sign is exact and |bound| never exceeds the
// true distance to the surface), so the voxeliser can prove a voxel pure from its centre alone
// and supersample only the voxels a surface may cross.
#include <vector>

#include "core/VolumeGeometry.h"

namespace cardio {

class PhantomSolid {
 public:
  // `axes` rows are the ellipsoid's orthonormal axes in world coordinates.
  static PhantomSolid ellipsoid(const Vec3& centre, const Mat3& axes, const Vec3& semiAxes,
                                double hu);
  static PhantomSolid capsule(const Vec3& a, const Vec3& b, double radius, double hu);
  static PhantomSolid cylinder(const Vec3& a, const Vec3& b, double radius, double hu);

  // Keeps only the points p with normal . p <= offset (normal is a unit vector).
  PhantomSolid& clip(const Vec3& normal, double offset);
  // Removes the coaxial ellipsoid with `innerSemiAxes` (ellipsoids only).
  PhantomSolid& hollow(const Vec3& innerSemiAxes);

  // The x values of the line (x, y, z) where bound() <= margin: an interval less a hole. Exact,
  // except that a cylinder's set for margin > 0 is a superset (its caps are not rounded).
  struct Span {
    double lo = 1, hi = 0, holeLo = 0, holeHi = 0;
    bool contains(double x) const { return x >= lo && x <= hi && !(x > holeLo && x < holeHi); }
  };
  Span span(double y, double z, double margin) const;

  bool contains(const Vec3& p) const;
  double bound(const Vec3& p) const;
  double hu() const { return hu_; }
  // World bounding box (of the unclipped shape).
  const Vec3& lower() const { return lower_; }
  const Vec3& upper() const { return upper_; }

 private:
  enum class Kind { Ellipsoid, Capsule, Cylinder };
  struct Plane {
    Vec3 normal;
    double offset;
  };
  Vec3 local(const Vec3& p) const;
  void ellipsoidSpan(const Vec3& o, double scale, const Vec3& inverseSemiAxes, double& lo,
                     double& hi) const;
  Span ownSpan(const Vec3& o, double margin) const;
  double ownBound(const Vec3& p) const;
  bool ownContains(const Vec3& p) const;

  Kind kind_ = Kind::Ellipsoid;
  double hu_ = 0;
  Vec3 centre_{0, 0, 0};  // ellipsoid centre, or segment start
  Mat3 axes_ = identityMatrix();
  Vec3 inverseSemiAxes_{1, 1, 1};
  double minSemiAxis_ = 1;
  bool hollow_ = false;
  Vec3 inverseInner_{1, 1, 1};
  double minInner_ = 1;
  Vec3 segment_{0, 0, 0};  // capsule/cylinder: end minus start
  double length_ = 0, radius_ = 0;
  std::vector<Plane> planes_;
  Vec3 lower_{0, 0, 0}, upper_{0, 0, 0};
};

}  // namespace cardio
