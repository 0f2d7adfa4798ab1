#include "core/raycast/RayCamera.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace cardio {

IndexBox indexBox(const std::array<int, 3>& dimensions) {
  IndexBox box;
  for (int a = 0; a < 3; ++a) {
    const bool slice = dimensions[a] == 1;
    box.low[a] = slice ? -0.5 : 0.0;
    box.high[a] = slice ? 0.5 : dimensions[a] - 1.0;
  }
  return box;
}

RayInterval intersectBox(const Vec3& origin, const Vec3& direction, const Vec3& lo,
                         const Vec3& hi) {
  double enter = -std::numeric_limits<double>::infinity();
  double exit = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    if (direction[a] == 0.0) {
      // Parallel to this slab: inside it for every t, or never.
      if (origin[a] < lo[a] || origin[a] > hi[a]) return {0.0, 0.0};
      continue;
    }
    double t0 = (lo[a] - origin[a]) / direction[a];
    double t1 = (hi[a] - origin[a]) / direction[a];
    if (t0 > t1) std::swap(t0, t1);
    enter = std::max(enter, t0);
    exit = std::min(exit, t1);
  }
  if (!(exit >= enter)) return {0.0, 0.0};
  return {enter, exit};
}

RayCamera::RayCamera(const Matrix4& inverseCompositeProjection, int width, int height)
    : inverse_(inverseCompositeProjection), width_(width), height_(height) {
  if (width <= 0 || height <= 0)
    throw std::invalid_argument("ray camera: image size must be positive, got " +
                                std::to_string(width) + "x" + std::to_string(height));
  for (double v : inverse_)
    if (!std::isfinite(v)) throw std::invalid_argument("ray camera: matrix is not finite");
  const Vec3 n = unproject(0, 0, -1), f = unproject(0, 0, 1);
  for (int a = 0; a < 3; ++a)
    if (!std::isfinite(n[a]) || !std::isfinite(f[a]))
      throw std::invalid_argument("ray camera: projection is singular");
}

Vec3 RayCamera::unproject(double x, double y, double z) const {
  const double in[4] = {x, y, z, 1.0};
  double out[4];
  for (int r = 0; r < 4; ++r) {
    out[r] = 0.0;
    for (int c = 0; c < 4; ++c) out[r] += inverse_[4 * r + c] * in[c];
  }
  return {out[0] / out[3], out[1] / out[3], out[2] / out[3]};
}

Ray RayCamera::pixelRay(int px, int py) const {
  const double x = 2.0 * (px + 0.5) / width_ - 1.0;
  const double y = 2.0 * (py + 0.5) / height_ - 1.0;
  const Vec3 nearPoint = unproject(x, y, -1.0), farPoint = unproject(x, y, 1.0);
  Vec3 d{farPoint[0] - nearPoint[0], farPoint[1] - nearPoint[1], farPoint[2] - nearPoint[2]};
  const double length = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  for (double& c : d) c /= length;
  return {nearPoint, d, length};
}

double RayCamera::depthDistance(int px, int py, double depth) const {
  const Ray ray = pixelRay(px, py);
  const double x = 2.0 * (px + 0.5) / width_ - 1.0;
  const double y = 2.0 * (py + 0.5) / height_ - 1.0;
  const Vec3 p = unproject(x, y, 2.0 * depth - 1.0);
  double t = 0.0;
  for (int a = 0; a < 3; ++a) t += (p[a] - ray.origin[a]) * ray.direction[a];
  return t;
}

RayInterval RayCamera::clipToVolume(const Ray& ray, const VolumeGeometry& g) {
  // The box is axis-aligned in index space; the map is affine, so t keeps its world meaning.
  const Vec3 o = g.worldToVoxel(ray.origin);
  const Vec3 tip =
      g.worldToVoxel({ray.origin[0] + ray.direction[0], ray.origin[1] + ray.direction[1],
                      ray.origin[2] + ray.direction[2]});
  const Vec3 d{tip[0] - o[0], tip[1] - o[1], tip[2] - o[2]};
  const IndexBox box = indexBox(g.dimensions);
  RayInterval r = intersectBox(o, d, box.low, box.high);
  if (r.exit <= r.enter) return {0.0, 0.0};
  r.enter = std::max(r.enter, 0.0);  // a camera inside the volume starts at the near plane
  if (r.exit <= r.enter) return {0.0, 0.0};
  return r;
}

}  // namespace cardio
