#include "core/VolumeGeometry.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace cardio {

Mat3 identityMatrix() { return Mat3{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}}; }

std::size_t VolumeGeometry::voxelCount() const {
  return static_cast<std::size_t>(dimensions[0]) * static_cast<std::size_t>(dimensions[1]) *
         static_cast<std::size_t>(dimensions[2]);
}

Vec3 VolumeGeometry::voxelToWorld(const Vec3& ijk) const {
  Vec3 out = origin;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out[r] += direction[r][c] * spacing[c] * ijk[c];
  return out;
}

Vec3 VolumeGeometry::worldToVoxel(const Vec3& world) const {
  // The direction matrix is orthonormal (validate() checks it), so its inverse is its transpose.
  Vec3 d{world[0] - origin[0], world[1] - origin[1], world[2] - origin[2]};
  Vec3 out{0, 0, 0};
  for (int c = 0; c < 3; ++c) {
    double s = 0;
    for (int r = 0; r < 3; ++r) s += direction[r][c] * d[r];
    out[c] = s / spacing[c];
  }
  return out;
}

Vec3 VolumeGeometry::extent() const {
  return {(dimensions[0] - 1) * spacing[0], (dimensions[1] - 1) * spacing[1],
          (dimensions[2] - 1) * spacing[2]};
}

bool VolumeGeometry::sameAs(const VolumeGeometry& o, double tol) const {
  if (dimensions != o.dimensions) return false;
  for (int a = 0; a < 3; ++a) {
    if (std::abs(spacing[a] - o.spacing[a]) > tol) return false;
    if (std::abs(origin[a] - o.origin[a]) > tol) return false;
    for (int b = 0; b < 3; ++b)
      if (std::abs(direction[a][b] - o.direction[a][b]) > tol) return false;
  }
  return true;
}

void VolumeGeometry::validate(const std::string& what) const {
  for (int a = 0; a < 3; ++a) {
    if (dimensions[a] < 1 || dimensions[a] > 65536)
      throw std::invalid_argument(what + ": impossible dimensions " + describe());
    if (!(spacing[a] > 0) || !std::isfinite(spacing[a]))
      throw std::invalid_argument(what + ": spacing must be positive and finite, got " +
                                  describe());
    if (!std::isfinite(origin[a])) throw std::invalid_argument(what + ": origin is not finite");
  }
  for (int c = 0; c < 3; ++c)
    for (int c2 = 0; c2 < 3; ++c2) {
      double dot = 0;
      for (int r = 0; r < 3; ++r) dot += direction[r][c] * direction[r][c2];
      if (std::abs(dot - (c == c2 ? 1.0 : 0.0)) > 1e-4)
        throw std::invalid_argument(what + ": direction matrix is not orthonormal");
    }
}

std::string VolumeGeometry::describe() const {
  std::ostringstream s;
  s << dimensions[0] << "x" << dimensions[1] << "x" << dimensions[2] << " voxels, spacing "
    << spacing[0] << "x" << spacing[1] << "x" << spacing[2] << " mm";
  return s.str();
}

}  // namespace cardio
