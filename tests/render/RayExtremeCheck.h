#pragma once
// The MIP / MinIP check of the raycasters (test_software_raycaster, test_hwrc): a transfer
// function whose opacity is linear in HU (0 at -1024, 1 at 3071), so a pixel's alpha gives back
// the HU it projected, against brute force: the extreme of Volume::sample (the trilinear field,
// clamped at the edges) over 1000 samples per voxel of the pixel's ray inside the volume. The
// brute force is below the true extreme by at most sqrt(3) G h / 2 (G the largest step between
// neighbouring voxels, h the index-space sample step). Also counts the pixels where the old
// sampled projection (samples `stepVoxels` of the smallest spacing apart from the ray's entry)
// would have read more than 1 HU below, so that the check is one that could fail.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "core/Volume.h"
#include "core/raycast/RayCamera.h"
#include "core/raycast/RgbaImage.h"
#include "core/raycast/TransferFunction.h"

namespace cardio {

inline TransferFunction linearOpacityTf() {
  TransferFunction tf;
  tf.addOpacity(-1024, 0.0);
  tf.addOpacity(3071, 1.0);
  tf.addColor(-1024, {1, 1, 1});
  return tf;
}

// Smooth random HU (trilinear-interpolated noise on a coarser grid plus voxel noise): extremes
// sit between samples along any ray.
inline Volume noiseVolume(const std::array<int, 3>& n, const Vec3& spacing, unsigned seed) {
  VolumeGeometry g;
  g.dimensions = n;
  g.spacing = spacing;
  g.origin = {-10.0, 5.0, 20.0};
  Volume v(g);
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> hu(-800, 1400);
  for (std::size_t i = 0; i < v.voxelCount(); ++i) v.data()[i] = static_cast<int16_t>(hu(rng));
  return v;
}

struct RayExtremeResult {
  int pixels = 0;        // pixels checked (rays that meet the volume)
  int sampledBelow = 0;  // where the old sampled projection read > 1 HU below the field's extreme
  double worst = 0;      // largest |projected - brute| beyond the brute-force bound, HU
};

inline double largestVoxelStep(const Volume& v) {
  const auto& n = v.dimensions();
  double g = 0;
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        if (i + 1 < n[0]) g = std::max(g, std::abs(double(v.at(i, j, k)) - v.at(i + 1, j, k)));
        if (j + 1 < n[1]) g = std::max(g, std::abs(double(v.at(i, j, k)) - v.at(i, j + 1, k)));
        if (k + 1 < n[2]) g = std::max(g, std::abs(double(v.at(i, j, k)) - v.at(i, j, k + 1)));
      }
  return g;
}

// Every `stride`-th pixel of `image` (rendered with linearOpacityTf) within `tolerance` HU of the
// brute force (beyond its bound).
inline RayExtremeResult checkRayExtremes(const Volume& v, const RayCamera& camera,
                                         const RgbaImage& image, bool maximum, double stepVoxels,
                                         double tolerance, int stride = 3) {
  const VolumeGeometry& g = v.geometry();
  const double bound = std::sqrt(3.0) * largestVoxelStep(v);
  const double minSpacing = std::min({g.spacing[0], g.spacing[1], g.spacing[2]});
  RayExtremeResult r;
  for (int py = 0; py < image.height(); py += stride)
    for (int px = 0; px < image.width(); px += stride) {
      const Ray ray = camera.pixelRay(px, py);
      const RayInterval span = RayCamera::clipToVolume(ray, g);
      if (span.empty()) continue;
      auto at = [&](double t) {
        const Vec3 ijk = g.worldToVoxel({ray.origin[0] + t * ray.direction[0],
                                         ray.origin[1] + t * ray.direction[1],
                                         ray.origin[2] + t * ray.direction[2]});
        return v.sample(ijk[0], ijk[1], ijk[2]);
      };
      const Vec3 a = g.worldToVoxel(ray.origin);
      const Vec3 b =
          g.worldToVoxel({ray.origin[0] + ray.direction[0], ray.origin[1] + ray.direction[1],
                          ray.origin[2] + ray.direction[2]});
      const double voxelsPerMm = std::hypot(b[0] - a[0], b[1] - a[1], b[2] - a[2]);
      const double length = (span.exit - span.enter) * voxelsPerMm;
      const long count = std::max(1L, static_cast<long>(std::ceil(length * 1000)));
      double brute = maximum ? -1e300 : 1e300;
      for (long s = 0; s <= count; ++s) {
        const double value = at(span.enter + (span.exit - span.enter) * s / count);
        brute = maximum ? std::max(brute, value) : std::min(brute, value);
      }
      double sampled = at(span.enter);
      for (double t = span.enter;; t += stepVoxels * minSpacing) {
        const double value = at(std::min(t, span.exit));
        sampled = maximum ? std::max(sampled, value) : std::min(sampled, value);
        if (t >= span.exit) break;
      }
      const double projected = image.pixel(px, py)[3] * 4095.0 - 1024.0;
      const double over = maximum ? projected - brute : brute - projected;
      const double slack = bound * length / count / 2;
      r.worst = std::max(r.worst, std::max(-over, over - slack));
      EXPECT_GE(over, -tolerance) << "pixel " << px << "," << py;
      EXPECT_LE(over, slack + tolerance) << "pixel " << px << "," << py;
      r.sampledBelow += (maximum ? brute - sampled : sampled - brute) > 1.0;
      ++r.pixels;
    }
  return r;
}

}  // namespace cardio
