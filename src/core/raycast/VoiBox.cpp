#include "core/raycast/VoiBox.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace cardio {
namespace {

constexpr int kBisections = 60;
constexpr double kEdgeOnPixels = 3;  // a face handle this close to the centre's is edge-on

std::array<double, 4> transform(const std::array<double, 16>& m, const std::array<double, 4>& v) {
  std::array<double, 4> r{};
  for (int i = 0; i < 4; ++i)
    for (int k = 0; k < 4; ++k) r[i] += m[4 * i + k] * v[k];
  return r;
}

// Gauss-Jordan with partial pivoting; false for a singular matrix.
bool invert(std::array<double, 16> m, std::array<double, 16>& inverse) {
  inverse = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  for (int c = 0; c < 4; ++c) {
    int pivot = c;
    for (int r = c + 1; r < 4; ++r)
      if (std::abs(m[4 * r + c]) > std::abs(m[4 * pivot + c])) pivot = r;
    if (!(std::abs(m[4 * pivot + c]) > 1e-300)) return false;
    for (int k = 0; k < 4; ++k) {
      std::swap(m[4 * c + k], m[4 * pivot + k]);
      std::swap(inverse[4 * c + k], inverse[4 * pivot + k]);
    }
    const double d = m[4 * c + c];
    for (int k = 0; k < 4; ++k) m[4 * c + k] /= d, inverse[4 * c + k] /= d;
    for (int r = 0; r < 4; ++r) {
      if (r == c) continue;
      const double f = m[4 * r + c];
      for (int k = 0; k < 4; ++k)
        m[4 * r + k] -= f * m[4 * c + k], inverse[4 * r + k] -= f * inverse[4 * c + k];
    }
  }
  return true;
}

}  // namespace

ScreenProjection::ScreenProjection(const std::array<double, 16>& worldToNdc, double x, double y,
                                   double width, double height)
    : m_(worldToNdc), x_(x), y_(y), width_(width), height_(height) {}

std::optional<ScreenPoint> ScreenProjection::project(const Vec3& p) const {
  const std::array<double, 4> clip = transform(m_, {p[0], p[1], p[2], 1.0});
  if (!(clip[3] > 0)) return std::nullopt;
  // NDC y up, the screen's y down.
  return ScreenPoint{x_ + 0.5 * (clip[0] / clip[3] + 1) * width_,
                     y_ + 0.5 * (1 - clip[1] / clip[3]) * height_};
}

std::optional<Vec3> ScreenProjection::unprojectAtDepthOf(const ScreenPoint& s,
                                                         const Vec3& reference) const {
  const std::array<double, 4> clip = transform(m_, {reference[0], reference[1], reference[2], 1});
  std::array<double, 16> inverse;
  if (!(clip[3] > 0) || !invert(m_, inverse)) return std::nullopt;
  const double ndcX = 2 * (s.x - x_) / width_ - 1, ndcY = 1 - 2 * (s.y - y_) / height_;
  const std::array<double, 4> w = transform(inverse, {ndcX, ndcY, clip[2] / clip[3], 1});
  if (!(std::abs(w[3]) > 1e-300)) return std::nullopt;
  return Vec3{w[0] / w[3], w[1] / w[3], w[2] / w[3]};
}

VoiBox::VoiBox(const Vec3& low, const Vec3& high, const Vec3& boundsLow, const Vec3& boundsHigh,
               double minSide)
    : low_(low), high_(high), boundsLow_(boundsLow), boundsHigh_(boundsHigh), minSide_(minSide) {
  for (int a = 0; a < 3; ++a) {
    if (!(boundsHigh[a] > boundsLow[a]))
      throw std::invalid_argument("VOI box: the volume's bounds are empty");
    if (!(minSide > 0 && minSide <= boundsHigh[a] - boundsLow[a]))
      throw std::invalid_argument("VOI box: the minimum side must be positive and fit the volume");
    const double tolerance = 1e-9 * (boundsHigh[a] - boundsLow[a]);
    if (!(low[a] >= boundsLow[a] - tolerance && high[a] <= boundsHigh[a] + tolerance &&
          high[a] - low[a] >= minSide - tolerance))
      throw std::invalid_argument("VOI box: the box is not inside the volume with sides >= " +
                                  std::to_string(minSide) + " mm");
  }
}

VoiBox VoiBox::clampedInto(const Vec3& low, const Vec3& high, const Vec3& boundsLow,
                           const Vec3& boundsHigh, double minSide) {
  Vec3 l, h;
  for (int a = 0; a < 3; ++a) {
    const double side = std::min(minSide, boundsHigh[a] - boundsLow[a]);
    l[a] = std::clamp(std::min(low[a], high[a]), boundsLow[a],
                      std::max(boundsLow[a], boundsHigh[a] - side));
    h[a] = std::clamp(std::max(low[a], high[a]), l[a] + side, std::max(l[a] + side, boundsHigh[a]));
  }
  return VoiBox(l, h, boundsLow, boundsHigh, minSide);
}

double VoiBox::fraction() const {
  double box = 1, volume = 1;
  for (int a = 0; a < 3; ++a) {
    box *= high_[a] - low_[a];
    volume *= boundsHigh_[a] - boundsLow_[a];
  }
  return box / volume;
}

Vec3 VoiBox::handle(int index) const {
  Vec3 p;
  for (int a = 0; a < 3; ++a) p[a] = 0.5 * (low_[a] + high_[a]);
  if (index >= 0 && index < kCentre) p[index / 2] = index % 2 ? high_[index / 2] : low_[index / 2];
  return p;
}

std::array<std::array<Vec3, 2>, 12> VoiBox::edges() const {
  std::array<std::array<Vec3, 2>, 12> e;
  const auto corner = [&](int c) {
    return Vec3{c & 1 ? high_[0] : low_[0], c & 2 ? high_[1] : low_[1], c & 4 ? high_[2] : low_[2]};
  };
  int n = 0;
  for (int c = 0; c < 8; ++c)
    for (int bit = 1; bit < 8; bit <<= 1)
      if (!(c & bit)) e[n++] = {corner(c), corner(c | bit)};
  return e;
}

int VoiBox::pick(const ScreenProjection& projection, const ScreenPoint& cursor,
                 double radius) const {
  const std::optional<ScreenPoint> centre = projection.project(handle(kCentre));
  int best = -1;
  double bestDistance = radius;
  for (int h = 0; h < kHandles; ++h) {
    const std::optional<ScreenPoint> s = projection.project(handle(h));
    if (!s) continue;
    // A face seen edge-on (its handle over the centre's) cannot be dragged along its normal.
    if (h != kCentre && centre && std::hypot(s->x - centre->x, s->y - centre->y) < kEdgeOnPixels)
      continue;
    const double d = std::hypot(s->x - cursor.x, s->y - cursor.y);
    // The centre only where no face handle is within reach.
    if (d <= bestDistance && (h != kCentre || best < 0)) {
      best = h;
      bestDistance = d;
    }
  }
  return best;
}

double VoiBox::dragFace(int face, const ScreenPoint& delta, const ScreenProjection& projection) {
  if (face < 0 || face >= kCentre)
    throw std::invalid_argument("VOI box: no face handle " + std::to_string(face));
  const int a = face / 2;
  const bool upper = face % 2;
  const Vec3 p = handle(face);
  // The face's coordinate x = p[a] + t along the axis, within what the volume and the minimum
  // size allow.
  const double lo = upper ? low_[a] + minSide_ : boundsLow_[a];
  const double hi = upper ? boundsHigh_[a] : high_[a] - minSide_;
  const auto screenAt = [&](double x) {
    Vec3 q = p;
    q[a] = x;
    return projection.project(q);
  };
  const std::optional<ScreenPoint> s0 = screenAt(p[a]);
  const double probe = 1e-3 * (boundsHigh_[a] - boundsLow_[a]);
  const std::optional<ScreenPoint> s1 = screenAt(p[a] + probe);
  if (!s0 || !s1) return 0;
  double dx = s1->x - s0->x, dy = s1->y - s0->y;
  const double length = std::hypot(dx, dy);
  if (length < 1e-9 * probe) return 0;  // edge-on: the axis points at the eye
  dx /= length, dy /= length;
  // The projected axis is a line on the screen (perspective keeps lines): the face goes where
  // its handle's projection has moved along it by delta's component, found by bisection (the
  // position along the line grows with x in front of the eye).
  const double target = delta.x * dx + delta.y * dy;
  const auto along = [&](double x) {
    const std::optional<ScreenPoint> s = screenAt(x);
    return s ? (s->x - s0->x) * dx + (s->y - s0->y) * dy : (x > p[a] ? 1e300 : -1e300);
  };
  double x = p[a];
  if (along(hi) <= target) {
    x = hi;
  } else if (along(lo) >= target) {
    x = lo;
  } else {
    double l = lo, h = hi;
    for (int i = 0; i < kBisections; ++i) {
      const double mid = 0.5 * (l + h);
      (along(mid) < target ? l : h) = mid;
    }
    x = 0.5 * (l + h);
  }
  const double moved = x - p[a];
  (upper ? high_ : low_)[a] = x;
  return moved;
}

Vec3 VoiBox::dragBox(const ScreenPoint& delta, const ScreenProjection& projection) {
  const Vec3 c = handle(kCentre);
  const std::optional<ScreenPoint> s = projection.project(c);
  if (!s) return {0, 0, 0};
  const std::optional<Vec3> to = projection.unprojectAtDepthOf({s->x + delta.x, s->y + delta.y}, c);
  if (!to) return {0, 0, 0};
  Vec3 target;
  for (int a = 0; a < 3; ++a) target[a] = (*to)[a];
  const Vec3 before = low_;
  moveCentreTo(target);
  return {low_[0] - before[0], low_[1] - before[1], low_[2] - before[2]};
}

void VoiBox::moveCentreTo(const Vec3& centre) {
  for (int a = 0; a < 3; ++a) {
    const double side = high_[a] - low_[a];
    const double l = std::clamp(centre[a] - 0.5 * side, boundsLow_[a], boundsHigh_[a] - side);
    low_[a] = l;
    high_[a] = l + side;
  }
}

void VoiBox::scaleTo(double fraction) {
  if (!(fraction > 0 && fraction <= 1))
    throw std::invalid_argument("VOI box: a fraction must be in (0, 1]");
  const Vec3 centre = handle(kCentre);
  const double k = std::cbrt(fraction / this->fraction());
  for (int a = 0; a < 3; ++a) {
    const double side =
        std::clamp(k * (high_[a] - low_[a]), minSide_, boundsHigh_[a] - boundsLow_[a]);
    low_[a] = centre[a] - 0.5 * side;
    high_[a] = centre[a] + 0.5 * side;
  }
  moveCentreTo(centre);
}

}  // namespace cardio
