#include "core/analysis/ChamberOutline.h"

#include <algorithm>
#include <cmath>

namespace cardio {

namespace {

constexpr double kLevel = 0.5;

double dotOf(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// The plane's pixel box over the mask's box, or false when the plane misses it.
bool pixelBox(const BloodPoolMask& mask, const VolumeGeometry& g, const ReslicePlane& plane,
              int box[4]) {
  const Vec3 n = plane.normal();
  double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300}, dLo = 1e300, dHi = -1e300;
  for (int c = 0; c < 8; ++c) {
    const Vec3 ijk{mask.lo[0] - 0.5 + ((c & 1) ? mask.dims[0] : 0),
                   mask.lo[1] - 0.5 + ((c & 2) ? mask.dims[1] : 0),
                   mask.lo[2] - 0.5 + ((c & 4) ? mask.dims[2] : 0)};
    const Vec3 w = g.voxelToWorld(ijk);
    const Vec3 d{w[0] - plane.centre()[0], w[1] - plane.centre()[1], w[2] - plane.centre()[2]};
    const double x = dotOf(d, plane.right()) / plane.spacingX() + 0.5 * (plane.width() - 1);
    const double y = dotOf(d, plane.up()) / plane.spacingY() + 0.5 * (plane.height() - 1);
    lo[0] = std::min(lo[0], x), hi[0] = std::max(hi[0], x);
    lo[1] = std::min(lo[1], y), hi[1] = std::max(hi[1], y);
    dLo = std::min(dLo, dotOf(d, n)), dHi = std::max(dHi, dotOf(d, n));
  }
  if (dLo > 0 || dHi < 0) return false;
  box[0] = std::max(0, static_cast<int>(std::floor(lo[0])));
  box[1] = std::min(plane.width() - 1, static_cast<int>(std::ceil(hi[0])));
  box[2] = std::max(0, static_cast<int>(std::floor(lo[1])));
  box[3] = std::min(plane.height() - 1, static_cast<int>(std::ceil(hi[1])));
  return box[1] > box[0] && box[3] > box[2];
}

}  // namespace

double ChamberOutline::fractionAt(const BloodPoolMask& mask, const VolumeGeometry& g,
                                  const Vec3& world) {
  const Vec3 v = g.worldToVoxel(world);
  double f[3];
  int i0[3];
  for (int a = 0; a < 3; ++a) {
    const double local = v[a] - mask.lo[a];
    if (!(local > -1 && local < mask.dims[a])) return 0;
    i0[a] = static_cast<int>(std::floor(local));
    f[a] = local - i0[a];
  }
  // Voxels past the box's faces count 0: the mask holds every non-zero fraction.
  auto at = [&](int i, int j, int k) {
    if (i < 0 || j < 0 || k < 0 || i >= mask.dims[0] || j >= mask.dims[1] || k >= mask.dims[2])
      return 0.0;
    return static_cast<double>(mask.at(i, j, k));
  };
  double sum = 0;
  for (int c = 0; c < 8; ++c) {
    const int di = c & 1, dj = (c >> 1) & 1, dk = (c >> 2) & 1;
    const double w = (di ? f[0] : 1 - f[0]) * (dj ? f[1] : 1 - f[1]) * (dk ? f[2] : 1 - f[2]);
    if (w > 0) sum += w * at(i0[0] + di, i0[1] + dj, i0[2] + dk);
  }
  return sum;
}

std::vector<OutlineSegment> ChamberOutline::onPlane(const BloodPoolMask& mask,
                                                    const VolumeGeometry& g,
                                                    const ReslicePlane& plane) {
  std::vector<OutlineSegment> out;
  int box[4];
  if (mask.fraction.empty() || !pixelBox(mask, g, plane, box)) return out;
  const int w = box[1] - box[0] + 1, h = box[3] - box[2] + 1;
  std::vector<double> f(static_cast<std::size_t>(w) * h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      f[static_cast<std::size_t>(y) * w + x] =
          fractionAt(mask, g, plane.pixelCentre(box[0] + x, box[2] + y)) - kLevel;
  auto value = [&](int x, int y) { return f[static_cast<std::size_t>(y) * w + x]; };
  // Where the line crosses the edge between two pixel corners.
  auto cross = [&](double xa, double ya, double va, double xb, double yb, double vb) {
    const double t = va / (va - vb);
    return plane.pixelCentre(box[0] + xa + t * (xb - xa), box[2] + ya + t * (yb - ya));
  };
  for (int y = 0; y + 1 < h; ++y)
    for (int x = 0; x + 1 < w; ++x) {
      // Corners counter-clockwise: 0 (x, y), 1 (x+1, y), 2 (x+1, y+1), 3 (x, y+1).
      const double v[4] = {value(x, y), value(x + 1, y), value(x + 1, y + 1), value(x, y + 1)};
      const double cx[4] = {0, 1, 1, 0}, cy[4] = {0, 0, 1, 1};
      Vec3 points[4];
      int count = 0;
      for (int e = 0; e < 4; ++e) {
        const int a = e, b = (e + 1) % 4;
        if ((v[a] >= 0) != (v[b] >= 0))
          points[count++] = cross(x + cx[a], y + cy[a], v[a], x + cx[b], y + cy[b], v[b]);
      }
      if (count == 2) {
        out.push_back({points[0], points[1]});
      } else if (count == 4) {
        // Saddle: the centre's sign decides which corners the line separates.
        const bool centreIn = v[0] + v[1] + v[2] + v[3] >= 0;
        const bool firstIn = v[0] >= 0;
        if (centreIn == firstIn) {
          out.push_back({points[0], points[1]});
          out.push_back({points[2], points[3]});
        } else {
          out.push_back({points[3], points[0]});
          out.push_back({points[1], points[2]});
        }
      }
    }
  return out;
}

}  // namespace cardio
