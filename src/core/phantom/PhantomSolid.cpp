#include "core/phantom/PhantomSolid.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/Vec3.h"

namespace cardio {

namespace {

// |q / r| - 1 scaled by the smallest semi-axis: q -> |q / r| is (1 / rmin)-Lipschitz, so this
// never overstates the distance to the ellipsoid surface and has the exact sign.
double ellipsoidBound(const Vec3& q, const Vec3& inverseSemiAxes, double minSemiAxis) {
  const double x = q[0] * inverseSemiAxes[0], y = q[1] * inverseSemiAxes[1],
               z = q[2] * inverseSemiAxes[2];
  return (std::sqrt(x * x + y * y + z * z) - 1.0) * minSemiAxis;
}

bool insideEllipsoid(const Vec3& q, const Vec3& inverseSemiAxes) {
  const double x = q[0] * inverseSemiAxes[0], y = q[1] * inverseSemiAxes[1],
               z = q[2] * inverseSemiAxes[2];
  return x * x + y * y + z * z <= 1.0;
}

// The interval where a x^2 + 2 b x + c <= 0 (a >= 0); empty as lo > hi.
void quadraticInterval(double a, double b, double c, double& lo, double& hi) {
  constexpr double kHuge = 1e300;
  if (a < 1e-300) {
    lo = c <= 0 ? -kHuge : 1;
    hi = c <= 0 ? kHuge : 0;
    return;
  }
  const double disc = b * b - a * c;
  if (disc < 0) {
    lo = 1;
    hi = 0;
    return;
  }
  const double r = std::sqrt(disc);
  lo = (-b - r) / a;
  hi = (-b + r) / a;
}

// The interval where from <= x0 + x k0 <= to.
void slabInterval(double x0, double k0, double from, double to, double& lo, double& hi) {
  constexpr double kHuge = 1e300;
  if (std::abs(k0) < 1e-300) {
    const bool in = x0 >= from && x0 <= to;
    lo = in ? -kHuge : 1;
    hi = in ? kHuge : 0;
    return;
  }
  lo = (from - x0) / k0;
  hi = (to - x0) / k0;
  if (lo > hi) std::swap(lo, hi);
}

}  // namespace

PhantomSolid PhantomSolid::ellipsoid(const Vec3& centre, const Mat3& axes, const Vec3& semiAxes,
                                     double hu) {
  if (!(semiAxes[0] > 0 && semiAxes[1] > 0 && semiAxes[2] > 0))
    throw std::invalid_argument("phantom ellipsoid: semi-axes must be positive");
  PhantomSolid s;
  s.kind_ = Kind::Ellipsoid;
  s.hu_ = hu;
  s.centre_ = centre;
  s.axes_ = axes;
  s.inverseSemiAxes_ = {1 / semiAxes[0], 1 / semiAxes[1], 1 / semiAxes[2]};
  s.minSemiAxis_ = std::min({semiAxes[0], semiAxes[1], semiAxes[2]});
  for (int i = 0; i < 3; ++i) {
    double e = 0;
    for (int j = 0; j < 3; ++j) e += std::pow(axes[j][i] * semiAxes[j], 2);
    e = std::sqrt(e);
    s.lower_[i] = centre[i] - e;
    s.upper_[i] = centre[i] + e;
  }
  return s;
}

PhantomSolid PhantomSolid::capsule(const Vec3& a, const Vec3& b, double radius, double hu) {
  PhantomSolid s;
  s.kind_ = Kind::Capsule;
  s.hu_ = hu;
  s.centre_ = a;
  s.segment_ = sub(b, a);
  s.length_ = norm(s.segment_);
  s.radius_ = radius;
  for (int i = 0; i < 3; ++i) {
    s.lower_[i] = std::min(a[i], b[i]) - radius;
    s.upper_[i] = std::max(a[i], b[i]) + radius;
  }
  return s;
}

PhantomSolid PhantomSolid::cylinder(const Vec3& a, const Vec3& b, double radius, double hu) {
  PhantomSolid s = capsule(a, b, radius, hu);
  if (!(s.length_ > 0)) throw std::invalid_argument("phantom cylinder: zero length");
  s.kind_ = Kind::Cylinder;
  return s;
}

PhantomSolid& PhantomSolid::clip(const Vec3& normal, double offset) {
  planes_.push_back({normal, offset});
  return *this;
}

PhantomSolid& PhantomSolid::hollow(const Vec3& innerSemiAxes) {
  if (kind_ != Kind::Ellipsoid) throw std::logic_error("phantom: only ellipsoids are hollowed");
  hollow_ = true;
  inverseInner_ = {1 / innerSemiAxes[0], 1 / innerSemiAxes[1], 1 / innerSemiAxes[2]};
  minInner_ = std::min({innerSemiAxes[0], innerSemiAxes[1], innerSemiAxes[2]});
  return *this;
}

Vec3 PhantomSolid::local(const Vec3& p) const {
  const Vec3 d = sub(p, centre_);
  return {dot(axes_[0], d), dot(axes_[1], d), dot(axes_[2], d)};
}

double PhantomSolid::ownBound(const Vec3& p) const {
  if (kind_ == Kind::Ellipsoid) {
    const Vec3 q = local(p);
    double b = ellipsoidBound(q, inverseSemiAxes_, minSemiAxis_);
    if (hollow_) b = std::max(b, -ellipsoidBound(q, inverseInner_, minInner_));
    return b;
  }
  const Vec3 d = sub(p, centre_);
  const double along = length_ > 0 ? dot(d, segment_) / length_ : 0.0;
  if (kind_ == Kind::Capsule) {
    const double t = std::clamp(along, 0.0, length_);
    const double f = length_ > 0 ? t / length_ : 0.0;
    const Vec3 c{d[0] - f * segment_[0], d[1] - f * segment_[1], d[2] - f * segment_[2]};
    return norm(c) - radius_;
  }
  // Exact distance to a flat-capped cylinder.
  const double radial = std::sqrt(std::max(0.0, dot(d, d) - along * along)) - radius_;
  const double axial = std::abs(along - 0.5 * length_) - 0.5 * length_;
  const double outside = std::hypot(std::max(radial, 0.0), std::max(axial, 0.0));
  return outside + std::min(std::max(radial, axial), 0.0);
}

void PhantomSolid::ellipsoidSpan(const Vec3& o, double scale, const Vec3& inverseSemiAxes,
                                 double& lo, double& hi) const {
  // |q(x) / r|^2 <= scale^2 along the line o + x e_x, a quadratic in x.
  const Vec3 q = local(o);
  double a = 0, b = 0, c = -scale * scale;
  for (int j = 0; j < 3; ++j) {
    const double alpha = q[j] * inverseSemiAxes[j], beta = axes_[j][0] * inverseSemiAxes[j];
    a += beta * beta;
    b += alpha * beta;
    c += alpha * alpha;
  }
  if (scale <= 0) {
    lo = 1;
    hi = 0;
    return;
  }
  quadraticInterval(a, b, c, lo, hi);
}

PhantomSolid::Span PhantomSolid::ownSpan(const Vec3& o, double margin) const {
  Span s;
  if (kind_ == Kind::Ellipsoid) {
    ellipsoidSpan(o, 1 + margin / minSemiAxis_, inverseSemiAxes_, s.lo, s.hi);
    if (hollow_) ellipsoidSpan(o, 1 - margin / minInner_, inverseInner_, s.holeLo, s.holeHi);
    return s;
  }
  const double radius = radius_ + margin;
  if (radius <= 0) return s;
  const Vec3 w = sub(o, centre_);
  const Vec3 k = length_ > 0
                     ? Vec3{segment_[0] / length_, segment_[1] / length_, segment_[2] / length_}
                     : Vec3{1, 0, 0};
  const double wk = dot(w, k);
  const Vec3 P{w[0] - wk * k[0], w[1] - wk * k[1], w[2] - wk * k[2]};
  const Vec3 Q{1 - k[0] * k[0], -k[0] * k[1], -k[0] * k[2]};
  double lo, hi, slabLo, slabHi;
  quadraticInterval(dot(Q, Q), dot(P, Q), dot(P, P) - radius * radius, lo, hi);
  if (kind_ == Kind::Cylinder) {
    slabInterval(wk, k[0], -margin, length_ + margin, slabLo, slabHi);
    s.lo = std::max(lo, slabLo);
    s.hi = std::min(hi, slabHi);
    return s;
  }
  // Capsule: the hull of the side's piece and the two end spheres (the solid is convex).
  slabInterval(wk, k[0], 0, length_, slabLo, slabHi);
  s.lo = std::max(lo, slabLo);
  s.hi = std::min(hi, slabHi);
  for (const Vec3& end : {centre_, Vec3{centre_[0] + segment_[0], centre_[1] + segment_[1],
                                        centre_[2] + segment_[2]}}) {
    const Vec3 d = sub(o, end);
    quadraticInterval(1, d[0], dot(d, d) - radius * radius, lo, hi);
    if (lo > hi) continue;
    if (s.lo > s.hi) {
      s.lo = lo;
      s.hi = hi;
    } else {
      s.lo = std::min(s.lo, lo);
      s.hi = std::max(s.hi, hi);
    }
  }
  return s;
}

PhantomSolid::Span PhantomSolid::span(double y, double z, double margin) const {
  const Vec3 o{0, y, z};
  Span s = ownSpan(o, margin);
  for (const Plane& plane : planes_) {
    if (s.lo > s.hi) break;
    double lo, hi;
    slabInterval(dot(plane.normal, o), plane.normal[0], -1e300, plane.offset + margin, lo, hi);
    s.lo = std::max(s.lo, lo);
    s.hi = std::min(s.hi, hi);
  }
  return s;
}

bool PhantomSolid::ownContains(const Vec3& p) const {
  if (kind_ == Kind::Ellipsoid) {
    const Vec3 q = local(p);
    return insideEllipsoid(q, inverseSemiAxes_) && !(hollow_ && insideEllipsoid(q, inverseInner_));
  }
  return ownBound(p) <= 0;
}

bool PhantomSolid::contains(const Vec3& p) const {
  for (const Plane& plane : planes_)
    if (dot(plane.normal, p) > plane.offset) return false;
  return ownContains(p);
}

double PhantomSolid::bound(const Vec3& p) const {
  // Intersection of conservative bounds: the largest one still never overstates the distance
  // to the outside, and all must be negative for the point to be inside.
  double b = ownBound(p);
  for (const Plane& plane : planes_) b = std::max(b, dot(plane.normal, p) - plane.offset);
  return b;
}

}  // namespace cardio
