#include "core/analysis/ChamberSeedFinder.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "core/FloodFill.h"
#include "core/analysis/DistanceTransform.h"
#include "core/ParallelFor.h"

namespace cardio {

namespace {

// The volume averaged over blocks of factor[a] voxels per axis, as a contrast mask.
std::vector<std::uint8_t> coarseContrast(const Volume& v, const std::array<int, 3>& factor,
                                         const std::array<int, 3>& dims) {
  std::vector<std::uint8_t> mask(static_cast<std::size_t>(dims[0]) * dims[1] * dims[2]);
  parallelFor(dims[2], [&](long k) {
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i) {
        double sum = 0;
        for (int c = 0; c < factor[2]; ++c)
          for (int b = 0; b < factor[1]; ++b)
            for (int a = 0; a < factor[0]; ++a)
              sum +=
                  v.at(i * factor[0] + a, j * factor[1] + b, static_cast<int>(k) * factor[2] + c);
        const double mean = sum / (factor[0] * factor[1] * factor[2]);
        mask[(static_cast<std::size_t>(k) * dims[1] + j) * dims[0] + i] =
            mean >= ChamberSeedFinder::kContrastHu;
      }
  });
  return mask;
}

}  // namespace

ChamberSeedFinder::ChamberSeedFinder(const Volume& volume) {
  const VolumeGeometry& g = volume.geometry();
  std::array<int, 3> factor{}, dims{};
  Vec3 spacing{};
  for (int a = 0; a < 3; ++a) {
    factor[a] = std::max(1, static_cast<int>(kCoarseMm / g.spacing[a]));
    dims[a] = g.dimensions[a] / factor[a];
    spacing[a] = g.spacing[a] * factor[a];
    if (dims[a] < 3) return;  // too small to hold a chamber
  }
  const std::vector<std::uint8_t> mask = coarseContrast(volume, factor, dims);
  const std::vector<float> D = DistanceTransform::compute(mask, dims, spacing);
  std::vector<std::uint8_t> labelled(mask.size(), 0);
  for (std::size_t n = 0; n < mask.size(); ++n) {
    if (!mask[n] || labelled[n]) continue;
    BloodPoolCandidate pool;
    std::size_t best = n;
    floodFill6(
        dims, n, labelled, [&](std::size_t m) { return mask[m] != 0; },
        [&](std::size_t m, int i, int j, int k) {
          if (D[m] > D[best]) best = m;
          if (i == 0 || j == 0 || k == 0 || i == dims[0] - 1 || j == dims[1] - 1 ||
              k == dims[2] - 1)
            pool.touchesEdge = true;
        });
    pool.radiusMm = D[best];
    const int i = static_cast<int>(best % dims[0]),
              j = static_cast<int>((best / dims[0]) % dims[1]),
              k = static_cast<int>(best / (static_cast<std::size_t>(dims[0]) * dims[1]));
    // The coarse voxel's centre in the fine grid's index space.
    pool.centreMm = g.voxelToWorld(
        {(i + 0.5) * factor[0] - 0.5, (j + 0.5) * factor[1] - 0.5, (k + 0.5) * factor[2] - 0.5});
    pools_.push_back(pool);
  }
}

std::optional<Vec3> ChamberSeedFinder::seed(const std::string& chamber) const {
  if (chamber != "lv" && chamber != "rv")
    throw std::invalid_argument("chamber must be lv or rv, got '" + chamber + "'");
  const BloodPoolCandidate* lv = nullptr;
  for (const auto& p : pools_)
    if (!p.touchesEdge && p.radiusMm >= kMinRadiusMm && (!lv || p.radiusMm > lv->radiusMm)) lv = &p;
  if (!lv) return std::nullopt;
  if (chamber == "lv") return lv->centreMm;
  const BloodPoolCandidate* rv = nullptr;
  for (const auto& p : pools_)
    if (&p != lv && !p.touchesEdge && p.radiusMm >= kMinRadiusMm &&
        p.centreMm[0] < lv->centreMm[0] && p.centreMm[1] < lv->centreMm[1] &&
        (!rv || p.centreMm[1] < rv->centreMm[1]))
      rv = &p;
  if (!rv) return std::nullopt;
  return rv->centreMm;
}

}  // namespace cardio
