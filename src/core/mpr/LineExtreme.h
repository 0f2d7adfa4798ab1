#pragma once
// The exact largest (MIP) or smallest (MinIP) value of a voxel grid's field along a straight
// segment, in continuous voxel index space (docs/MPR.md, "Exact MIP and MinIP").
//
// Trilinear: inside one cell each fraction u, v, w is linear in the segment's parameter, so the
// field f = k0 + k1 u + k2 v + k3 w + k4 uv + k5 uw + k6 vw + k7 uvw is a cubic in it. Its
// extremes on the segment lie where it crosses a cell face (a voxel plane i = m), at the
// segment's ends, or where the cubic's derivative (a quadratic) vanishes inside a cell: the
// walk visits the cells in order (a DDA over the voxel planes of each axis) and takes f there.
// Outside [0, n - 1] on an axis the index is clamped, as Volume::sample does: the field is
// constant along that axis there and the planes 0 and n - 1 are faces like the others.
// Nearest voxel: the field is piecewise constant between the planes m + 1/2; the walk takes the
// voxel of every piece it passes through.
//
// The sampled fold it replaces (samples at most half a voxel apart) misses where the field
// peaks between samples: on a 1.7 x 1.7 x 2.5 mm grid an axial 7 mm MIP slab read below the
// maximum of its voxel planes at most pixels. Shared by the CPU Reslicer and SOFTRC; the GLSL
// reslice and HWRC walk the same way (shaders/line_extreme.glsl).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

namespace cardio {

// The grid has n[0] x n[1] x n[2] voxels, voxel (i, j, k) at offset i stride[0] + j stride[1]
// + k stride[2]; `value(offset)` returns the field there. The segment is p0 + t d for t in
// [t0, t1] (t0 <= t1), and should lie within the volume (the caller clips it; beyond the grid
// the edge voxels extend). Maximum: MIP (else MinIP); Nearest: nearest voxel (else trilinear).
template <typename Real, bool Maximum, bool Nearest, typename Value>
Real lineExtreme(const int n[3], const std::ptrdiff_t stride[3], const Real p0[3], const Real d[3],
                 Real t0, Real t1, const Value& value) {
  constexpr Real kInf = std::numeric_limits<Real>::infinity();
  Real best = Maximum ? -kInf : kInf;
  auto keep = [&](Real v) { best = Maximum ? std::max(best, v) : std::min(best, v); };
  // The planes the field changes form across: m + offset, m = 0 .. planes[a].
  const Real offset = Nearest ? Real(0.5) : Real(0);
  int m[3], dir[3], planes[3];
  Real next[3], inverse[3];
  std::ptrdiff_t up[3];  // offset to the upper corner (0 on a one-voxel axis)
  auto crossing = [&](int a) {
    return m[a] < 0 || m[a] > planes[a] ? kInf : (Real(m[a]) + offset - p0[a]) * inverse[a];
  };
  for (int a = 0; a < 3; ++a) {
    planes[a] = Nearest ? n[a] - 2 : n[a] - 1;
    dir[a] = d[a] > 0 ? 1 : d[a] < 0 ? -1 : 0;
    inverse[a] = dir[a] ? 1 / d[a] : Real(0);
    up[a] = n[a] > 1 ? stride[a] : 0;
    const Real x = p0[a] + t0 * d[a] - offset;
    m[a] = dir[a] > 0 ? std::max(int(std::floor(x)) + 1, 0)
                      : std::min(int(std::ceil(x)) - 1, planes[a]);
    next[a] = dir[a] ? crossing(a) : kInf;
  }
  // The cell of piece [ta, tb] (or its voxel, nearest), found from the piece's midpoint: its
  // lowest voxel's offset, and the fractions u0 + du s (s = t - ta) along each axis.
  struct Cell {
    Real c[8];  // corners, x fastest
    Real u0[3], du[3];
    Real bound;  // the corners' extreme: the field inside the cell never passes it
    Real at(Real s) const {
      const Real u = u0[0] + du[0] * s, v = u0[1] + du[1] * s, w = u0[2] + du[2] * s;
      const Real c00 = c[0] + u * (c[1] - c[0]), c10 = c[2] + u * (c[3] - c[2]);
      const Real c01 = c[4] + u * (c[5] - c[4]), c11 = c[6] + u * (c[7] - c[6]);
      const Real c0 = c00 + v * (c10 - c00), c1 = c01 + v * (c11 - c01);
      return c0 + w * (c1 - c0);
    }
  };
  auto cellOf = [&](Real ta, Real tb, Cell& cell) {
    const Real tm = (ta + tb) / 2;
    std::ptrdiff_t base = 0;
    for (int a = 0; a < 3; ++a) {
      const Real x = p0[a] + tm * d[a];
      if (Nearest) {
        base += std::clamp(int(x + Real(0.5)), 0, n[a] - 1) * stride[a];  // x + 0.5 >= 0
        continue;
      }
      if (x > 0 && x < Real(n[a] - 1)) {
        const int lo = std::min(int(x), n[a] - 2);
        base += lo * stride[a];
        cell.u0[a] = p0[a] + ta * d[a] - Real(lo);
        cell.du[a] = d[a];
      } else {  // clamped to the first or last voxel: constant along this axis
        const int lo = x > 0 ? std::max(n[a] - 2, 0) : 0;
        base += lo * stride[a];
        cell.u0[a] = x > 0 && n[a] > 1 ? Real(1) : Real(0);
        cell.du[a] = 0;
      }
    }
    if (Nearest) {
      cell.bound = value(base);
      return;
    }
    for (int k = 0; k < 8; ++k)
      cell.c[k] = value(base + (k & 1 ? up[0] : 0) + (k & 2 ? up[1] : 0) + (k & 4 ? up[2] : 0));
    Real b = cell.c[0];
    for (int k = 1; k < 8; ++k) b = Maximum ? std::max(b, cell.c[k]) : std::min(b, cell.c[k]);
    cell.bound = b;
  };
  // The cubic's stationary points inside the piece: f'(s) = A s^2 + B s + C from f's
  // polynomial form in u, v, w.
  auto turningPoints = [&](const Cell& cell, Real length) {
    const Real* c = cell.c;
    const Real k1 = c[1] - c[0], k2 = c[2] - c[0], k3 = c[4] - c[0];
    const Real k4 = c[3] - c[1] - c[2] + c[0], k5 = c[5] - c[1] - c[4] + c[0];
    const Real k6 = c[6] - c[2] - c[4] + c[0];
    const Real k7 = c[7] - c[3] - c[5] - c[6] + c[1] + c[2] + c[4] - c[0];
    const Real u = cell.u0[0], v = cell.u0[1], w = cell.u0[2];
    const Real a = cell.du[0], b = cell.du[1], e = cell.du[2];
    const Real A = 3 * k7 * a * b * e;
    const Real B =
        2 * (k4 * a * b + k5 * a * e + k6 * b * e + k7 * (a * b * w + a * e * v + b * e * u));
    const Real C = k1 * a + k2 * b + k3 * e + k4 * (u * b + v * a) + k5 * (u * e + w * a) +
                   k6 * (v * e + w * b) + k7 * (a * v * w + b * u * w + e * u * v);
    auto root = [&](Real r) {
      if (r > 0 && r < length) keep(cell.at(r));
    };
    if (A == 0) {
      if (B != 0) root(-C / B);
      return;
    }
    const Real disc = B * B - 4 * A * C;
    if (disc < 0) return;
    const Real q = -(B + std::copysign(std::sqrt(disc), B)) / 2;  // no cancellation
    root(q / A);
    if (q != 0) root(C / q);
  };
  // Each piece's far end (the field is continuous across faces: one value per end, and the
  // segment's start), then its turning points when its corners could beat the best so far
  // (the field inside a cell never passes its corners: this skips work, never a result).
  bool first = true;
  auto piece = [&](Real ta, Real tb) {
    Cell cell;
    cellOf(ta, tb, cell);
    if (Nearest) return keep(cell.bound);
    if (first) keep(cell.at(0));
    first = false;
    keep(cell.at(tb - ta));
    if (Maximum ? cell.bound > best : cell.bound < best) turningPoints(cell, tb - ta);
  };
  Real t = t0;
  for (;;) {
    const Real tn = std::min(std::min(t1, next[0]), std::min(next[1], next[2]));
    if (tn > t || t1 == t0) piece(t, std::max(tn, t));
    if (!(tn < t1)) break;
    for (int a = 0; a < 3; ++a)
      while (next[a] <= tn) {
        m[a] += dir[a];
        next[a] = crossing(a);
      }
    t = std::max(t, tn);
  }
  return best;
}

}  // namespace cardio
