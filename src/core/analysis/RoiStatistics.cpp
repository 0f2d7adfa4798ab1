#include "core/analysis/RoiStatistics.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/Vec3.h"
#include "core/TextFormat.h"
#include "core/mpr/Reslicer.h"

namespace cardio {
namespace {

struct PixelPoint {
  double x, y;
};

// Continuous pixel coordinates of a world point projected onto the plane.
PixelPoint toPixel(const ReslicePlane& plane, const Vec3& p) {
  const Vec3 d = sub(p, plane.centre());
  return {dot(d, plane.right()) / plane.spacingX() + (plane.width() - 1) / 2.0,
          dot(d, plane.up()) / plane.spacingY() + (plane.height() - 1) / 2.0};
}

void checkInPlane(const Measurement& roi, const ReslicePlane& plane) {
  const double cosine = std::abs(dot(roiNormal(roi), plane.normal()));
  if (cosine < 1 - 1e-6)
    throw std::invalid_argument("ROI statistics: the " + measurementKindName(roi.kind) +
                                " is not parallel to the image plane (|cos| " +
                                std::to_string(cosine) + ")");
  const double off = distanceFromPlane(roi, plane.centre(), plane.normal());
  const double tolerance = std::min(plane.spacingX(), plane.spacingY()) / 2;
  if (off > tolerance)
    throw std::invalid_argument("ROI statistics: the " + measurementKindName(roi.kind) + " is " +
                                std::to_string(off) + " mm from the image plane (at most " +
                                std::to_string(tolerance) + " mm)");
}

// Pixel range [lo, hi] covering [a, b] in continuous coordinates, clipped to the image.
std::pair<int, int> span(double a, double b, int size) {
  return {std::max(0, static_cast<int>(std::floor(a)) - 1),
          std::min(size - 1, static_cast<int>(std::ceil(b)) + 1)};
}

// Even-odd crossing rule with half-open edges (pnpoly).
bool insidePolygon(const std::vector<PixelPoint>& v, double x, double y) {
  bool in = false;
  for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) {
    if ((v[i].y > y) != (v[j].y > y) &&
        x < (v[j].x - v[i].x) * (y - v[i].y) / (v[j].y - v[i].y) + v[i].x)
      in = !in;
  }
  return in;
}

struct Box {
  std::pair<int, int> x, y;
};

RoiStatistics accumulate(const SliceImage& hu, const ReslicePlane& plane, const Box& box,
                         const std::function<bool(int, int)>& contains) {
  std::vector<double> values;
  for (int y = box.y.first; y <= box.y.second; ++y)
    for (int x = box.x.first; x <= box.x.second; ++x)
      if (hu.inside(x, y) && contains(x, y)) values.push_back(hu.at(x, y));
  RoiStatistics s;
  if (values.empty()) return s;
  s.pixels = values.size();
  double sum = 0;
  s.minHu = s.maxHu = values.front();
  for (double v : values) {
    sum += v;
    s.minHu = std::min(s.minHu, v);
    s.maxHu = std::max(s.maxHu, v);
  }
  s.meanHu = sum / s.pixels;
  double sq = 0;  // two passes: no cancellation for large HU with a small spread
  for (double v : values) sq += (v - s.meanHu) * (v - s.meanHu);
  s.sdHu = std::sqrt(sq / s.pixels);
  s.areaMm2 = s.pixels * plane.spacingX() * plane.spacingY();
  return s;
}

RoiStatistics ellipseStatistics(const Measurement& roi, const ReslicePlane& plane,
                                const SliceImage& hu) {
  const Vec3& c = roi.points[0];
  const Vec3 a = sub(roi.points[1], c), b = sub(roi.points[2], c);
  const double aa = dot(a, a), bb = dot(b, b);
  const PixelPoint centre = toPixel(plane, c);
  // Half extents along the plane's axes of an ellipse c + a cos t + b sin t.
  const double hx = std::hypot(dot(a, plane.right()), dot(b, plane.right())) / plane.spacingX();
  const double hy = std::hypot(dot(a, plane.up()), dot(b, plane.up())) / plane.spacingY();
  const Box box{span(centre.x - hx, centre.x + hx, plane.width()),
                span(centre.y - hy, centre.y + hy, plane.height())};
  return accumulate(hu, plane, box, [&](int x, int y) {
    const Vec3 d = sub(plane.pixelCentre(x, y), c);
    const double u = dot(d, a) / aa, v = dot(d, b) / bb;
    return u * u + v * v <= 1;
  });
}

RoiStatistics polygonStatistics(const Measurement& roi, const ReslicePlane& plane,
                                const SliceImage& hu) {
  std::vector<PixelPoint> v;
  for (const Vec3& p : roi.points) v.push_back(toPixel(plane, p));
  double x0 = v[0].x, x1 = v[0].x, y0 = v[0].y, y1 = v[0].y;
  for (const PixelPoint& p : v) {
    x0 = std::min(x0, p.x), x1 = std::max(x1, p.x);
    y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  }
  const Box box{span(x0, x1, plane.width()), span(y0, y1, plane.height())};
  return accumulate(hu, plane, box, [&](int x, int y) { return insidePolygon(v, x, y); });
}

Vec3 roiCentre(const Measurement& roi) {
  if (roi.kind == MeasurementKind::Ellipse) return roi.points[0];
  Vec3 centre{0, 0, 0};
  for (const Vec3& p : roi.points) centre = add(centre, scale(p, 1.0 / roi.points.size()));
  return centre;
}

// Half the ROI's extent along unit axis `axis` from `centre`, in mm.
double halfExtent(const Measurement& roi, const Vec3& centre, const Vec3& axis) {
  if (roi.kind == MeasurementKind::Ellipse)
    return std::hypot(dot(sub(roi.points[1], roi.points[0]), axis),
                      dot(sub(roi.points[2], roi.points[0]), axis)) +
           std::abs(dot(sub(roi.points[0], centre), axis));
  double h = 0;
  for (const Vec3& p : roi.points) h = std::max(h, std::abs(dot(sub(p, centre), axis)));
  return h;
}

Vec3 column(const VolumeGeometry& g, int axis) {
  return {g.direction[0][axis], g.direction[1][axis], g.direction[2][axis]};
}

// The voxel axis the ROI's normal runs along, or -1 (oblique, or the axes not orthogonal).
int normalAxis(const Measurement& roi, const VolumeGeometry& g) {
  const Vec3 n = roiNormal(roi);
  for (int k = 0; k < 3; ++k) {
    const Vec3 a = column(g, (k + 1) % 3), b = column(g, (k + 2) % 3), c = column(g, k);
    const bool orthogonal =
        std::abs(dot(a, b)) < 1e-6 && std::abs(dot(a, c)) < 1e-6 && std::abs(dot(b, c)) < 1e-6;
    if (orthogonal && std::abs(dot(n, c)) >= 1 - 1e-6) return k;
  }
  return -1;
}

}  // namespace

RoiStatistics roiStatistics(const Measurement& roi, const ReslicePlane& plane,
                            const SliceImage& hu) {
  if (!isRoi(roi.kind))
    throw std::invalid_argument("ROI statistics of a " + measurementKindName(roi.kind) +
                                " measurement");
  validateMeasurement(roi);
  if (hu.width() != plane.width() || hu.height() != plane.height())
    throw std::invalid_argument("ROI statistics: the image is " + std::to_string(hu.width()) + "x" +
                                std::to_string(hu.height()) + ", its plane " +
                                std::to_string(plane.width()) + "x" +
                                std::to_string(plane.height()));
  checkInPlane(roi, plane);
  return roi.kind == MeasurementKind::Ellipse ? ellipseStatistics(roi, plane, hu)
                                              : polygonStatistics(roi, plane, hu);
}

ReslicePlane roiPlane(const Measurement& roi, const VolumeGeometry& geometry) {
  if (!isRoi(roi.kind))
    throw std::invalid_argument("a plane through a " + measurementKindName(roi.kind) +
                                " measurement");
  validateMeasurement(roi);
  const int k = normalAxis(roi, geometry);
  const Vec3& s = geometry.spacing;
  if (k < 0) return roiPlane(roi, std::min({s[0], s[1], s[2]}));
  const int a = std::min((k + 1) % 3, (k + 2) % 3), b = std::max((k + 1) % 3, (k + 2) % 3);
  const Vec3 centre = roiCentre(roi), n = column(geometry, k);
  // The voxel centre nearest the ROI's centre in the plane's two axes, moved along the normal
  // into the ROI's plane: every pixel centre is then a voxel centre's projection.
  Vec3 ijk = geometry.worldToVoxel(centre);
  ijk[a] = std::round(ijk[a]);
  ijk[b] = std::round(ijk[b]);
  const Vec3 q = geometry.voxelToWorld(ijk);
  const Vec3 onPlane = add(q, scale(n, dot(sub(centre, q), n)));
  const Vec3 right = column(geometry, a), up = column(geometry, b);
  // Odd sides, two pixels of margin past the ROI (and the half pixel the centre moved).
  auto side = [&](const Vec3& axis, double spacing) {
    return 2 * static_cast<int>(std::ceil(halfExtent(roi, onPlane, axis) / spacing)) + 5;
  };
  return ReslicePlane(onPlane, right, up, s[a], s[b], side(right, s[a]), side(up, s[b]));
}

RoiStatistics roiHuStatistics(const Measurement& roi, const Volume& volume) {
  const ReslicePlane plane = roiPlane(roi, volume.geometry());
  return roiStatistics(roi, plane, Reslicer().reslice(volume, plane));
}

std::string roiStatisticsText(const Measurement& roi, const RoiStatistics& r, std::size_t phase) {
  const std::string area = formatNumbers("area %.1f mm\xc2\xb2", roiAreaMm2(roi));
  if (r.pixels == 0) return area + "; outside the volume: no statistics";
  return formatNumbers("mean %.1f \xc2\xb1 %.1f HU, ", r.meanHu, r.sdHu) +
         formatNumbers("min %.1f HU, max %.1f HU, ", r.minHu, r.maxHu) + area + " (" +
         std::to_string(r.pixels) + " pixels at phase " + std::to_string(phase) +
         (roi.phase ? ")" : ", the phase shown)");
}

std::size_t roiPhase(const Measurement& roi, std::size_t shownPhase) {
  return roi.phase.value_or(shownPhase);
}

ReslicePlane roiPlane(const Measurement& roi, double spacingMm) {
  if (!isRoi(roi.kind))
    throw std::invalid_argument("a plane through a " + measurementKindName(roi.kind) +
                                " measurement");
  validateMeasurement(roi);
  if (!(spacingMm > 0)) throw std::invalid_argument("ROI plane: the spacing must be positive");
  const Vec3 n = roiNormal(roi);
  const Vec3 centre = roiCentre(roi);
  Vec3 right = sub(roi.points[1], roi.points[0]);
  const double along = dot(right, n);
  for (int i = 0; i < 3; ++i) right[i] -= along * n[i];
  double radius = 0;
  for (const Vec3& p : roi.points)
    radius = std::max(radius, std::sqrt(dot(sub(p, centre), sub(p, centre))));
  // Odd, so the centre is a pixel centre; two pixels of margin past the farthest point.
  const int side = 2 * static_cast<int>(std::ceil(radius / spacingMm)) + 5;
  const Vec3 up = cross(n, right);
  return ReslicePlane(centre, right, up, spacingMm, spacingMm, side, side);
}

}  // namespace cardio
