#include "render/SlicerGeometry.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/Vec3.h"

namespace cardio {

namespace {

using Point = SlicerGeometry::Point;

// The box's 12 edges as corner pairs (corners differ in one bit).
constexpr std::array<std::array<int, 2>, 12> kEdges{{{0, 1},
                                                     {2, 3},
                                                     {4, 5},
                                                     {6, 7},
                                                     {0, 2},
                                                     {1, 3},
                                                     {4, 6},
                                                     {5, 7},
                                                     {0, 4},
                                                     {1, 5},
                                                     {2, 6},
                                                     {3, 7}}};

}  // namespace

SlicerGeometry::SlicerGeometry(const std::array<Point, 8>& corners, const Point& eye,
                               const Point& view, double spacing) {
  const double length = std::sqrt(dot(view, view));
  if (!(spacing > 0) || !std::isfinite(spacing))
    throw std::invalid_argument("3DTM: the slice spacing must be a positive number of mm");
  if (!(length > 0) || !std::isfinite(length))
    throw std::invalid_argument("3DTM: the view direction is zero");
  view_ = {view[0] / length, view[1] / length, view[2] / length};
  double nearest = std::numeric_limits<double>::max();
  double farthest = std::numeric_limits<double>::lowest();
  for (const Point& c : corners) {
    const double s = dot(sub(c, eye), view_);
    nearest = std::min(nearest, s);
    farthest = std::max(farthest, s);
  }
  // Planes exactly through a corner or face cut it in a degenerate polygon: only interior ones.
  for (long k = static_cast<long>(std::floor(farthest / spacing)); k * spacing > nearest; --k)
    if (k * spacing < farthest) addPlane(corners, eye, k * spacing);
}

std::vector<float> SlicerGeometry::boxFaces(const std::array<Point, 8>& corners) {
  // Each face: the 4 corners sharing one bit value, in cyclic order.
  constexpr std::array<std::array<int, 4>, 6> kFaces{
      {{0, 2, 6, 4}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 5, 7, 6}}};
  std::vector<float> triangles;
  for (const auto& face : kFaces)
    for (int corner : {face[0], face[1], face[2], face[0], face[2], face[3]})
      for (int a = 0; a < 3; ++a) triangles.push_back(static_cast<float>(corners[corner][a]));
  return triangles;
}

void SlicerGeometry::addPlane(const std::array<Point, 8>& corners, const Point& eye,
                              double distance) {
  std::array<double, 8> f;
  for (int c = 0; c < 8; ++c) f[c] = dot(sub(corners[c], eye), view_) - distance;
  std::vector<Point> polygon;
  for (const auto& [a, b] : kEdges) {
    if ((f[a] < 0) == (f[b] < 0)) continue;
    const double w = f[a] / (f[a] - f[b]);
    polygon.push_back({corners[a][0] + w * (corners[b][0] - corners[a][0]),
                       corners[a][1] + w * (corners[b][1] - corners[a][1]),
                       corners[a][2] + w * (corners[b][2] - corners[a][2])});
  }
  if (polygon.size() < 3) return;
  // The cut of a convex box is convex: order its points by angle about their centroid.
  Point centre{0, 0, 0};
  for (const Point& p : polygon)
    for (int a = 0; a < 3; ++a) centre[a] += p[a] / polygon.size();
  const Point u = sub(polygon[0], centre);
  const Point v = cross(view_, u);
  auto angle = [&](const Point& p) {
    const Point d = sub(p, centre);
    return std::atan2(dot(d, v), dot(d, u));
  };
  std::sort(polygon.begin(), polygon.end(),
            [&](const Point& a, const Point& b) { return angle(a) < angle(b); });
  for (std::size_t i = 1; i + 1 < polygon.size(); ++i)
    for (const Point* p : {&polygon[0], &polygon[i], &polygon[i + 1]})
      for (int a = 0; a < 3; ++a) triangles_.push_back(static_cast<float>((*p)[a]));
  ++planes_;
}

}  // namespace cardio
