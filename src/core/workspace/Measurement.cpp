#include "core/workspace/Measurement.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/Vec3.h"

namespace cardio {
namespace {

constexpr double kPi = 3.14159265358979323846;

void expectKind(const Measurement& m, MeasurementKind kind, const char* what) {
  if (m.kind != kind)
    throw std::invalid_argument(std::string(what) + " of a " + measurementKindName(m.kind) +
                                " measurement");
}

// Newell's method: the area-weighted normal of a closed polygon, |n| = 2 * area.
Vec3 newellNormal(const std::vector<Vec3>& p) {
  Vec3 n{0, 0, 0};
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3& a = p[i];
    const Vec3& b = p[(i + 1) % p.size()];
    n[0] += (a[1] - b[1]) * (a[2] + b[2]);
    n[1] += (a[2] - b[2]) * (a[0] + b[0]);
    n[2] += (a[0] - b[0]) * (a[1] + b[1]);
  }
  return n;
}

std::size_t requiredPoints(MeasurementKind kind) {
  switch (kind) {
    case MeasurementKind::Distance:
      return 2;
    case MeasurementKind::Angle:
    case MeasurementKind::Ellipse:
      return 3;
    case MeasurementKind::Polygon:
      return 0;  // at least 3
    case MeasurementKind::Point:
      return 1;
  }
  return 0;
}

void fail(const Measurement& m, const std::string& problem) {
  throw std::invalid_argument(measurementKindName(m.kind) + " measurement: " + problem);
}

void validateCount(const Measurement& m) {
  const std::size_t n = m.points.size();
  const std::size_t want = requiredPoints(m.kind);
  if (want && n != want)
    fail(m, "needs " + std::to_string(want) + " points, has " + std::to_string(n));
  if (!want && n < 3) fail(m, "needs at least 3 vertices, has " + std::to_string(n));
}

void validateShape(const Measurement& m) {
  const auto& p = m.points;
  switch (m.kind) {
    case MeasurementKind::Distance:
    case MeasurementKind::Point:
      break;
    case MeasurementKind::Angle:
      if (norm(sub(p[0], p[1])) == 0 || norm(sub(p[2], p[1])) == 0)
        fail(m, "an arm has zero length (a point on the vertex)");
      break;
    case MeasurementKind::Ellipse: {
      const Vec3 a = sub(p[1], p[0]), b = sub(p[2], p[0]);
      if (norm(a) == 0 || norm(b) == 0) fail(m, "a semi-axis has zero length");
      const double c = std::abs(dot(a, b)) / (norm(a) * norm(b));
      if (c > kPerpendicularTolerance)
        fail(m, "the semi-axes are not perpendicular (angle " +
                    std::to_string(std::acos(std::min(1.0, c)) * 180 / kPi) + " degrees)");
      break;
    }
    case MeasurementKind::Polygon: {
      const Vec3 n = newellNormal(p);
      if (norm(n) == 0) fail(m, "the vertices enclose no area");
      // The plane through the vertices' mean with Newell's normal (the best-fitting plane for
      // a nearly flat outline): any vertex off it by more than the tolerance means not flat.
      Vec3 mean{0, 0, 0};
      for (const Vec3& v : p)
        for (int i = 0; i < 3; ++i) mean[i] += v[i] / p.size();
      const double offMean = distanceFromPlane(m, mean, roiNormal(m));
      if (offMean > kCoplanarToleranceMm)
        fail(m, "the vertices are not in one plane (" + std::to_string(offMean) +
                    " mm off, tolerance " + std::to_string(kCoplanarToleranceMm) + " mm)");
      break;
    }
  }
}

}  // namespace

bool Measurement::operator==(const Measurement& o) const {
  return id == o.id && kind == o.kind && points == o.points && text == o.text && phase == o.phase &&
         view == o.view;
}

std::string measurementKindName(MeasurementKind kind) {
  switch (kind) {
    case MeasurementKind::Distance:
      return "distance";
    case MeasurementKind::Angle:
      return "angle";
    case MeasurementKind::Ellipse:
      return "ellipse";
    case MeasurementKind::Polygon:
      return "polygon";
    case MeasurementKind::Point:
      return "point";
  }
  return "?";
}

MeasurementKind parseMeasurementKind(const std::string& name) {
  for (MeasurementKind k :
       {MeasurementKind::Distance, MeasurementKind::Angle, MeasurementKind::Ellipse,
        MeasurementKind::Polygon, MeasurementKind::Point})
    if (measurementKindName(k) == name) return k;
  throw std::invalid_argument("unknown measurement kind \"" + name +
                              "\" (distance, angle, ellipse, polygon, point)");
}

bool isRoi(MeasurementKind kind) {
  return kind == MeasurementKind::Ellipse || kind == MeasurementKind::Polygon;
}

void validateMeasurement(const Measurement& m) {
  validateCount(m);
  for (std::size_t i = 0; i < m.points.size(); ++i)
    for (double c : m.points[i])
      if (!std::isfinite(c)) fail(m, "point " + std::to_string(i) + " is not finite");
  validateShape(m);
}

double distanceMm(const Measurement& m) {
  expectKind(m, MeasurementKind::Distance, "distance");
  validateMeasurement(m);
  return norm(sub(m.points[1], m.points[0]));
}

double angleDegrees(const Measurement& m) {
  expectKind(m, MeasurementKind::Angle, "angle");
  validateMeasurement(m);
  const Vec3 a = sub(m.points[0], m.points[1]), b = sub(m.points[2], m.points[1]);
  // atan2(|a x b|, a.b) keeps full precision near 0 and 180 degrees, where acos does not.
  return std::atan2(norm(cross(a, b)), dot(a, b)) * 180 / kPi;
}

Vec3 roiNormal(const Measurement& m) {
  if (!isRoi(m.kind)) fail(m, "not an ROI");
  const Vec3 n = m.kind == MeasurementKind::Ellipse
                     ? cross(sub(m.points[1], m.points[0]), sub(m.points[2], m.points[0]))
                     : newellNormal(m.points);
  const double len = norm(n);
  if (len == 0) fail(m, "encloses no area");
  return {n[0] / len, n[1] / len, n[2] / len};
}

double roiAreaMm2(const Measurement& m) {
  if (!isRoi(m.kind)) fail(m, "not an ROI");
  validateMeasurement(m);
  if (m.kind == MeasurementKind::Ellipse)
    return kPi * norm(sub(m.points[1], m.points[0])) * norm(sub(m.points[2], m.points[0]));
  // Newell's normal has length twice the area; its component along the plane's normal is the
  // signed area, whatever the vertex order.
  return std::abs(dot(newellNormal(m.points), roiNormal(m))) / 2;
}

bool visibleAtPhase(const Measurement& m, std::size_t phase) {
  return !m.phase || *m.phase == phase;
}

double distanceFromPlane(const Measurement& m, const Vec3& point, const Vec3& normal) {
  double worst = 0;
  for (const Vec3& p : m.points) worst = std::max(worst, std::abs(dot(sub(p, point), normal)));
  return worst;
}

}  // namespace cardio
