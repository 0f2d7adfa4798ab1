#pragma once
// Segments one contrast-filled chamber in one phase and measures its volume.
//  1. Region growing: the 6-connected voxels at or above the study threshold (BloodThreshold)
//     reached from the seed (a seed just outside the pool moves to the nearest pool voxel
//     within kSeedSearchMm).
//  2. Papillary muscles and trabeculae: with `papillaryInPool` (the default) every hole the pool
//     encloses in an axial slice is filled and counted as blood; otherwise they stay out.
//  3. Leak guard at narrow necks (valve planes): D is the distance (mm) from each pool voxel to
//     the nearest voxel outside the pool. The pool is flooded from the maxima of D downwards (a
//     watershed of the distance map); each maximum starts a basin, and a basin's peak is the
//     radius of its largest inscribed ball. Where two basins meet at a saddle of height D_s
//     (the radius of the neck between them) they stay apart when
//         D_s < kNeckFraction * min(peak_a, peak_b)  and both hold >= kMinBasinMl already,
//     and merge otherwise. The chamber is the basin of the seed (the seed climbs D to its local
//     maximum, the chamber's centre). So an open aortic valve (neck 7 mm between the LV and the
//     14 mm aorta in the phantom) or a leaky mitral ring cuts the aorta or atrium off, while
//     the chamber's own recesses (apex, RV horns, noise ripples of D) stay in.
//  4. Volume by partial-volume fraction: chamber voxels whose six neighbours are all chamber
//     count 1; the chamber's boundary voxels, and the voxels below threshold touching them,
//     count BloodThreshold::bloodFraction(HU).
#include <array>
#include <cstddef>
#include <vector>

#include "core/analysis/BloodThreshold.h"
#include "core/Volume.h"

namespace cardio {

struct BloodPoolOptions {
  bool papillaryInPool = true;
  bool keepMask = false;  // fill BloodPool::mask (the viewer's surface and outlines)
};

// What step 4 counted, voxel by voxel, over a box of the volume: 1 inside the chamber, the
// partial-volume fraction on its boundary and the voxels touching it, 0 elsewhere (the cut-off
// pool beyond a neck included). Summed and multiplied by the voxel volume it is volumeMl; its
// 0.5 iso-surface is the chamber wall.
struct BloodPoolMask {
  std::array<int, 3> lo{0, 0, 0}, dims{0, 0, 0};  // the box: first voxel and size, in voxels
  std::vector<float> fraction;                    // x fastest, dims[0] * dims[1] * dims[2]
  float at(int i, int j, int k) const {
    return fraction[(static_cast<std::size_t>(k) * dims[1] + j) * dims[0] + i];
  }
};

struct BloodPool {
  bool found = false;      // false: no pool voxel near the seed
  double volumeMl = 0;     // partial-volume weighted
  double cutOffMl = 0;     // pool volume beyond the necks, left out by the leak guard
  Vec3 centreMm{0, 0, 0};  // the largest inscribed ball's centre (a seed for other phases)
  double inscribedRadiusMm = 0;
  BloodPoolMask mask;  // with BloodPoolOptions::keepMask only
};

class BloodPoolSegmenter {
 public:
  static constexpr double kNeckFraction = 0.7, kMinBasinMl = 3;
  static constexpr double kSeedSearchMm = 5;

  BloodPoolSegmenter(const BloodThreshold& threshold, const BloodPoolOptions& options = {});
  // Throws std::invalid_argument when the seed lies outside the volume.
  BloodPool segment(const Volume& volume, const Vec3& seedMm) const;

 private:
  BloodThreshold threshold_;
  BloodPoolOptions options_;
};

}  // namespace cardio
