#include "core/phantom/PhantomVoxeliser.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "core/phantom/PhantomAnatomy.h"

namespace cardio {

namespace {

using Span = PhantomSolid::Span;
using Pieces = std::vector<std::pair<double, double>>;  // still unpainted parts of a sub-row

// Removes the part of `open` inside `span` (using `rest` as scratch); returns its length.
double paint(Pieces& open, Pieces& rest, const Span& span) {
  double covered = 0;
  rest.clear();
  auto keep = [&rest](double a, double b) {
    if (b > a) rest.emplace_back(a, b);
  };
  for (const auto& [a, b] : open) {
    const double lo = std::max(a, span.lo), hi = std::min(b, span.hi);
    if (!(hi > lo)) {
      keep(a, b);
      continue;
    }
    keep(a, lo);
    keep(hi, b);
    const double holeLo = std::clamp(span.holeLo, lo, hi);
    const double holeHi = std::clamp(span.holeHi, lo, hi);
    if (holeHi > holeLo) {
      covered += (hi - lo) - (holeHi - holeLo);
      keep(holeLo, holeHi);
    } else {
      covered += hi - lo;
    }
  }
  open.swap(rest);
  return covered;
}

}  // namespace

// The solids a row of voxels may meet (highest precedence first) with, computed on demand, the
// x spans where each may touch a voxel, where it fills one, and where it covers each sub-row.
struct PhantomVoxeliser::Row {
  double y = 0, z = 0;
  std::vector<const PhantomSolid*> solids;
  std::vector<char> isBackground, spansReady, subReady;
  std::vector<Span> touches, fills, sub;
  Pieces open, rest;

  void ensureSpans(std::size_t n, double halfDiagonal) {
    if (spansReady[n]) return;
    touches[n] = solids[n]->span(y, z, halfDiagonal);
    fills[n] = solids[n]->span(y, z, -halfDiagonal);
    spansReady[n] = 1;
  }
};

PhantomVoxeliser::PhantomVoxeliser(const std::vector<PhantomSolid>& solids,
                                   const VolumeGeometry& geometry, std::size_t backgroundCount,
                                   const float* background)
    : solids_(solids),
      geometry_(geometry),
      backgroundCount_(background ? backgroundCount : 0),
      background_(background) {
  const Vec3& s = geometry.spacing;
  half_ = {0.5 * s[0], 0.5 * s[1], 0.5 * s[2]};
  halfDiagonal_ = std::sqrt(half_[0] * half_[0] + half_[1] * half_[1] + half_[2] * half_[2]);
}

bool PhantomVoxeliser::overlaps(const PhantomSolid& s, int axis, double c) const {
  return c + half_[axis] >= s.lower()[axis] && c - half_[axis] <= s.upper()[axis];
}

double PhantomVoxeliser::offset(int a, int axis) const {
  return ((a + 0.5) / kSub - 0.5) * geometry_.spacing[axis];
}

void PhantomVoxeliser::slice(int k, float* values) const {
  const auto& d = geometry_.dimensions;
  const double z = geometry_.origin[2] + k * geometry_.spacing[2];
  std::vector<std::size_t> inSlice;
  for (std::size_t n = solids_.size(); n-- > 0;)
    if (overlaps(solids_[n], 2, z)) inSlice.push_back(n);
  Row row;
  row.z = z;
  for (int j = 0; j < d[1]; ++j) {
    row.y = geometry_.origin[1] + j * geometry_.spacing[1];
    row.solids.clear();
    row.isBackground.clear();
    for (std::size_t n : inSlice)
      if (overlaps(solids_[n], 1, row.y)) {
        row.solids.push_back(&solids_[n]);
        row.isBackground.push_back(n < backgroundCount_);
      }
    const std::size_t count = row.solids.size();
    row.touches.resize(count);
    row.fills.resize(count);
    row.sub.resize(count * kSub * kSub);
    row.spansReady.assign(count, 0);
    row.subReady.assign(count, 0);
    const std::size_t first = (static_cast<std::size_t>(k) * d[1] + j) * d[0];
    for (int i = 0; i < d[0]; ++i)
      values[static_cast<std::size_t>(j) * d[0] + i] =
          static_cast<float>(value(row, geometry_.origin[0] + i * geometry_.spacing[0], first + i));
  }
}

double PhantomVoxeliser::value(Row& row, double x, std::size_t index) const {
  for (std::size_t n = 0; n < row.solids.size(); ++n) {
    // Every solid from here down was voxelised into the background already.
    if (row.isBackground[n]) return background_[index];
    if (!overlaps(*row.solids[n], 0, x)) continue;
    row.ensureSpans(n, halfDiagonal_);
    if (!row.touches[n].contains(x)) continue;
    if (row.fills[n].contains(x)) return row.solids[n]->hu();
    return supersample(row, n, x);
  }
  return PhantomAnatomy::kAirHu;
}

double PhantomVoxeliser::supersample(Row& row, std::size_t first, double x) const {
  const double x0 = x - half_[0], x1 = x + half_[0];
  for (std::size_t m = first; m < row.solids.size(); ++m) {
    row.ensureSpans(m, halfDiagonal_);
    if (row.subReady[m] || !row.touches[m].contains(x)) continue;
    for (int c = 0; c < kSub; ++c)
      for (int b = 0; b < kSub; ++b)
        row.sub[(m * kSub + c) * kSub + b] =
            row.solids[m]->span(row.y + offset(b, 1), row.z + offset(c, 2), 0);
    row.subReady[m] = 1;
  }
  double sum = 0;
  for (int s = 0; s < kSub * kSub; ++s) {
    row.open.assign(1, {x0, x1});
    for (std::size_t m = first; m < row.solids.size() && !row.open.empty(); ++m)
      if (row.touches[m].contains(x))
        sum += row.solids[m]->hu() * paint(row.open, row.rest, row.sub[m * kSub * kSub + s]);
    for (const auto& [a, b] : row.open) sum += PhantomAnatomy::kAirHu * (b - a);
  }
  return sum / (kSub * kSub * (x1 - x0));
}

}  // namespace cardio
