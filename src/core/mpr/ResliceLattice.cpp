#include "core/mpr/ResliceLattice.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace cardio {

namespace {

// The world-to-voxel transform rounds: a plane through voxel centres would land 1e-15 off them
// and no longer reproduce the voxels bit for bit. Values that close to a multiple of 1/1024
// (voxel centres, half and quarter voxel steps) are put on it.
double snapped(double v) {
  const double grid = std::round(v * 1024.0) / 1024.0;
  return std::abs(v - grid) < 1e-9 ? grid : v;
}

Vec3 snapped(const Vec3& v) { return {snapped(v[0]), snapped(v[1]), snapped(v[2])}; }

Vec3 difference(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }

}  // namespace

ResliceLattice ResliceLattice::build(const VolumeGeometry& geometry, const ReslicePlane& plane,
                                     double slabMm, SlabMode mode) {
  if (!(slabMm >= 0) || !std::isfinite(slabMm))
    throw std::invalid_argument("slab thickness must be >= 0 mm, got " + std::to_string(slabMm));
  if (mode != SlabMode::Thin && slabMm <= 0)
    throw std::invalid_argument("a " + slabModeName(mode) + " slab needs a thickness > 0 mm");
  ResliceLattice lattice;
  double first = 0;
  if (mode != SlabMode::Thin) {
    const Vec3& s = geometry.spacing;
    const double half = 0.5 * std::min({s[0], s[1], s[2]});
    lattice.samples = static_cast<int>(std::ceil(slabMm / half - 1e-9)) + 1;
    lattice.sampleSpacingMm = slabMm / (lattice.samples - 1);
    first = -0.5 * slabMm;
  }
  const Vec3 o = geometry.worldToVoxel(plane.pixelCentre(0, 0, first));
  lattice.origin = snapped(o);
  lattice.stepX = snapped(difference(geometry.worldToVoxel(plane.pixelCentre(1, 0, first)), o));
  lattice.stepY = snapped(difference(geometry.worldToVoxel(plane.pixelCentre(0, 1, first)), o));
  lattice.stepSample = snapped(difference(
      geometry.worldToVoxel(plane.pixelCentre(0, 0, first + lattice.sampleSpacingMm)), o));
  return lattice;
}

}  // namespace cardio
