#pragma once
// Segments one contrast-filled chamber in one phase and measures its volume.
//  1. Region growing: the 6-connected voxels at or above the study threshold (BloodThreshold)
//     reached from the seed (a seed just outside the pool moves to the nearest pool voxel
//     within kSeedSearchMm).
//  2. Papillary muscles and trabeculae: with `papillaryInPool` (the default) every hole the pool
//     encloses in an axial slice is filled and counted as blood; otherwise they stay out.
//  3. Leak guard at narrow necks (valve planes): D is the distance (mm) from each pool voxel to
//     the nearest non-pool voxel. From the seed, D is climbed to its local maximum: the centre
//     of the chamber, D = rho, the radius of its largest inscribed ball. The pool's "cores" are
//     the connected parts of D > kNeckFraction * rho; each pool voxel joins the core whose flood
//     reaches it first when the pool is flooded from all cores in order of decreasing D (a
//     watershed of the distance map). The chamber is the seed's core and what it floods, so a
//     neck narrower than kNeckFraction * rho (an open aortic valve, a mitral ring) separates the
//     chamber from whatever lies beyond (aorta, atrium) wherever that has a core of its own.
//  4. Volume by partial-volume fraction: chamber voxels whose six neighbours are all chamber
//     count 1; the chamber's boundary voxels, and the voxels below threshold touching them,
//     count BloodThreshold::bloodFraction(HU).
#include <cstddef>

#include "core/BloodThreshold.h"
#include "core/Volume.h"

namespace cardio {

struct BloodPoolOptions {
  bool papillaryInPool = true;
};

struct BloodPool {
  bool found = false;      // false: no pool voxel near the seed
  double volumeMl = 0;     // partial-volume weighted
  std::size_t voxels = 0;  // chamber voxels at or above threshold (after hole filling)
  double cutOffMl = 0;     // pool volume beyond the necks, left out by the leak guard
  Vec3 centreMm{0, 0, 0};  // the largest inscribed ball's centre (a seed for other phases)
  double inscribedRadiusMm = 0;
};

class BloodPoolSegmenter {
 public:
  static constexpr double kNeckFraction = 0.7;
  static constexpr double kSeedSearchMm = 5;

  BloodPoolSegmenter(const BloodThreshold& threshold, const BloodPoolOptions& options = {});
  // Throws std::invalid_argument when the seed lies outside the volume.
  BloodPool segment(const Volume& volume, const Vec3& seedMm) const;

 private:
  BloodThreshold threshold_;
  BloodPoolOptions options_;
};

}  // namespace cardio
