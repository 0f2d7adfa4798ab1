#include "core/analysis/BloodPoolSegmenter.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "core/FloodFill.h"
#include "core/analysis/DistanceTransform.h"

namespace cardio {

namespace {

// A box of the volume, padded so the pool never touches its faces (unless the volume's).
struct Crop {
  std::array<int, 3> lo{0, 0, 0}, dims{0, 0, 0};
  std::size_t size() const { return static_cast<std::size_t>(dims[0]) * dims[1] * dims[2]; }
  std::size_t index(int i, int j, int k) const {
    return (static_cast<std::size_t>(k) * dims[1] + j) * dims[0] + i;
  }
  std::array<int, 3> ijk(std::size_t n) const {
    const int i = static_cast<int>(n % dims[0]);
    const int j = static_cast<int>((n / dims[0]) % dims[1]);
    return {i, j, static_cast<int>(n / (static_cast<std::size_t>(dims[0]) * dims[1]))};
  }
  bool inside(int i, int j, int k) const {
    return i >= 0 && j >= 0 && k >= 0 && i < dims[0] && j < dims[1] && k < dims[2];
  }
};

constexpr int kSteps[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};

// Voxel nearest the seed at or above threshold within `radiusMm`, or false.
bool startVoxel(const Volume& v, const Vec3& seedMm, double threshold, double radiusMm,
                std::array<int, 3>& start) {
  const VolumeGeometry& g = v.geometry();
  const Vec3 c = g.worldToVoxel(seedMm);
  double best = radiusMm * radiusMm;
  bool found = false;
  int lo[3], hi[3];
  for (int a = 0; a < 3; ++a) {
    lo[a] = std::max(0, static_cast<int>(std::floor(c[a] - radiusMm / g.spacing[a])));
    hi[a] =
        std::min(g.dimensions[a] - 1, static_cast<int>(std::ceil(c[a] + radiusMm / g.spacing[a])));
  }
  for (int k = lo[2]; k <= hi[2]; ++k)
    for (int j = lo[1]; j <= hi[1]; ++j)
      for (int i = lo[0]; i <= hi[0]; ++i) {
        if (v.at(i, j, k) < threshold) continue;
        const double dx = (i - c[0]) * g.spacing[0], dy = (j - c[1]) * g.spacing[1],
                     dz = (k - c[2]) * g.spacing[2];
        const double d2 = dx * dx + dy * dy + dz * dz;
        if (d2 <= best) {
          best = d2;
          start = {i, j, k};
          found = true;
        }
      }
  return found;
}

// The 6-connected voxels >= threshold reached from `start`, as a mask over their padded box.
std::vector<std::uint8_t> growRegion(const Volume& v, const std::array<int, 3>& start,
                                     double threshold, Crop& crop) {
  const auto& d = v.dimensions();
  std::vector<std::uint8_t> visited(v.voxelCount(), 0);
  std::vector<std::array<int, 3>> members;
  std::array<int, 3> lo = start, hi = start;
  floodFill6(
      d, v.index(start[0], start[1], start[2]), visited,
      [&](std::size_t n) { return v.data()[n] >= threshold; },
      [&](std::size_t, int i, int j, int k) {
        members.push_back({i, j, k});
        lo = {std::min(lo[0], i), std::min(lo[1], j), std::min(lo[2], k)};
        hi = {std::max(hi[0], i), std::max(hi[1], j), std::max(hi[2], k)};
      });
  for (int a = 0; a < 3; ++a) {
    crop.lo[a] = std::max(0, lo[a] - 2);
    crop.dims[a] = std::min(d[a] - 1, hi[a] + 2) - crop.lo[a] + 1;
  }
  std::vector<std::uint8_t> pool(crop.size(), 0);
  for (const auto& p : members)
    pool[crop.index(p[0] - crop.lo[0], p[1] - crop.lo[1], p[2] - crop.lo[2])] = 1;
  return pool;
}

// Fills the background the pool encloses within each axial slice (papillary muscles and
// trabeculae inside the cavity).
void fillSliceHoles(std::vector<std::uint8_t>& pool, const Crop& crop) {
  const int nx = crop.dims[0], ny = crop.dims[1];
  std::vector<std::uint8_t> outside(static_cast<std::size_t>(nx) * ny);
  for (int k = 0; k < crop.dims[2]; ++k) {
    std::uint8_t* slice = pool.data() + crop.index(0, 0, k);
    std::fill(outside.begin(), outside.end(), 0);
    auto fillFrom = [&](int i, int j) {
      floodFill6(
          {nx, ny, 1}, static_cast<std::size_t>(j) * nx + i, outside,
          [&](std::size_t n) { return !slice[n]; }, [](std::size_t, int, int, int) {});
    };
    for (int i = 0; i < nx; ++i) fillFrom(i, 0), fillFrom(i, ny - 1);
    for (int j = 0; j < ny; ++j) fillFrom(0, j), fillFrom(nx - 1, j);
    for (std::size_t n = 0; n < outside.size(); ++n)
      if (!outside[n]) slice[n] = 1;
  }
}

// Climbs the distance map from `start` to a local maximum (26-neighbourhood).
std::size_t climb(const std::vector<float>& D, const Crop& crop, std::array<int, 3> p) {
  for (;;) {
    std::array<int, 3> best = p;
    for (int dk = -1; dk <= 1; ++dk)
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di) {
          const int i = p[0] + di, j = p[1] + dj, k = p[2] + dk;
          if (crop.inside(i, j, k) &&
              D[crop.index(i, j, k)] > D[crop.index(best[0], best[1], best[2])])
            best = {i, j, k};
        }
    if (best == p) return crop.index(p[0], p[1], p[2]);
    p = best;
  }
}

// Basins of the distance map, flooded from its maxima in order of decreasing D (a watershed).
// Where two basins meet at a saddle of height D_s they merge unless the neck is narrow,
// D_s < neckFraction * min(peak_a, peak_b), and both already hold at least minVoxels (a thin
// recess of the chamber itself never does). find() gives each pool voxel's basin.
class NeckWatershed {
 public:
  NeckWatershed(const std::vector<std::uint8_t>& pool, const std::vector<float>& D,
                const Crop& crop, double neckFraction, std::size_t minVoxels)
      : parent_(pool.size(), -1), peak_(pool.size(), 0.f), size_(pool.size(), 0) {
    std::vector<std::int64_t> order;
    for (std::size_t n = 0; n < pool.size(); ++n)
      if (pool[n]) order.push_back(static_cast<std::int64_t>(n));
    std::sort(order.begin(), order.end(),
              [&D](std::int64_t a, std::int64_t b) { return D[a] > D[b]; });
    for (const std::int64_t n : order) {
      const auto p = crop.ijk(static_cast<std::size_t>(n));
      std::int64_t own = -1;
      for (const auto& s : kSteps) {
        const int i = p[0] + s[0], j = p[1] + s[1], k = p[2] + s[2];
        if (!crop.inside(i, j, k)) continue;
        const std::int64_t q = static_cast<std::int64_t>(crop.index(i, j, k));
        if (parent_[q] < 0) continue;  // outside the pool, or not flooded yet
        const std::int64_t basin = find(q);
        if (own < 0) {
          own = basin;
        } else if (basin != own) {
          const bool neck = D[n] < neckFraction * std::min(peak_[own], peak_[basin]) &&
                            std::min(size_[own], size_[basin]) >= minVoxels;
          if (neck) continue;
          parent_[basin] = own;
          peak_[own] = std::max(peak_[own], peak_[basin]);
          size_[own] += size_[basin];
        }
      }
      parent_[n] = own < 0 ? n : own;
      if (own < 0) peak_[n] = D[n];
      ++size_[own < 0 ? n : own];
    }
  }

  std::int64_t find(std::int64_t n) {
    while (parent_[n] != n) n = parent_[n] = parent_[parent_[n]];
    return n;
  }
  bool inPool(std::size_t n) const { return parent_[n] >= 0; }

 private:
  std::vector<std::int64_t> parent_;
  std::vector<float> peak_;
  std::vector<std::size_t> size_;
};

}  // namespace

BloodPoolSegmenter::BloodPoolSegmenter(const BloodThreshold& threshold,
                                       const BloodPoolOptions& options)
    : threshold_(threshold), options_(options) {}

BloodPool BloodPoolSegmenter::segment(const Volume& volume, const Vec3& seedMm) const {
  const VolumeGeometry& g = volume.geometry();
  const Vec3 c = g.worldToVoxel(seedMm);
  for (int a = 0; a < 3; ++a)
    if (!(c[a] > -0.5 && c[a] < g.dimensions[a] - 0.5)) {
      std::ostringstream s;
      s << "blood pool: seed (" << seedMm[0] << ", " << seedMm[1] << ", " << seedMm[2]
        << ") mm is outside the volume";
      throw std::invalid_argument(s.str());
    }
  BloodPool result;
  std::array<int, 3> start{};
  const double t = threshold_.thresholdHu();
  if (!startVoxel(volume, seedMm, t, kSeedSearchMm, start)) return result;

  Crop crop;
  std::vector<std::uint8_t> pool = growRegion(volume, start, t, crop);
  if (options_.papillaryInPool) fillSliceHoles(pool, crop);
  const std::vector<float> D = DistanceTransform::compute(pool, crop.dims, g.spacing);
  const std::size_t centre =
      climb(D, crop, {start[0] - crop.lo[0], start[1] - crop.lo[1], start[2] - crop.lo[2]});
  result.inscribedRadiusMm = D[centre];
  const double voxelMl = g.spacing[0] * g.spacing[1] * g.spacing[2] / 1000;
  NeckWatershed basins(pool, D, crop, kNeckFraction,
                       static_cast<std::size_t>(std::ceil(kMinBasinMl / voxelMl)));
  std::vector<std::uint8_t> member(pool.size(), 0);
  const std::int64_t chamber = basins.find(static_cast<std::int64_t>(centre));
  for (std::size_t n = 0; n < pool.size(); ++n)
    member[n] = basins.inPool(n) && basins.find(static_cast<std::int64_t>(n)) == chamber;

  auto inChamber = [&](int i, int j, int k) {
    return crop.inside(i, j, k) && member[crop.index(i, j, k)];
  };
  if (options_.keepMask) {
    result.mask.lo = crop.lo;
    result.mask.dims = crop.dims;
    result.mask.fraction.assign(crop.size(), 0.0f);
  }
  auto count = [&](std::size_t n, double fraction) {
    if (options_.keepMask) result.mask.fraction[n] = static_cast<float>(fraction);
    return fraction;
  };
  double sum = 0;
  std::size_t cut = 0;
  for (int k = 0; k < crop.dims[2]; ++k)
    for (int j = 0; j < crop.dims[1]; ++j)
      for (int i = 0; i < crop.dims[0]; ++i) {
        const std::size_t n = crop.index(i, j, k);
        int touching = 0;
        for (const auto& s : kSteps) touching += inChamber(i + s[0], j + s[1], k + s[2]);
        const double hu = volume.at(i + crop.lo[0], j + crop.lo[1], k + crop.lo[2]);
        if (member[n]) {
          sum += count(n, touching == 6 ? 1.0 : threshold_.bloodFraction(hu));
        } else if (pool[n]) {
          ++cut;
        } else if (touching > 0) {
          sum += count(n, threshold_.bloodFraction(hu));
        }
      }
  result.found = true;
  result.volumeMl = sum * voxelMl;
  result.cutOffMl = cut * voxelMl;
  const auto p = crop.ijk(centre);
  result.centreMm = g.voxelToWorld(
      {double(p[0] + crop.lo[0]), double(p[1] + crop.lo[1]), double(p[2] + crop.lo[2])});
  return result;
}

}  // namespace cardio
