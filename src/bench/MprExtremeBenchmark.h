#pragma once
// The MIP / MinIP part of `bench --suite mpr` (docs/MPR.md, "Exact MIP and MinIP"): the field's
// exact extreme along each pixel's slab (core/mpr/LineExtreme, shaders/line_extreme.glsl)
// against the fold of the lattice's samples it replaced (Reslicer::Options::sampledExtremes),
// CPU and GLSL, timed side by side, each image's error against brute force: the extreme of the
// trilinear field over 1000 samples per voxel of the slab (of the smallest spacing), on every
// `stride`-th pixel of both axes whose slab lies wholly inside the volume.
#include <functional>
#include <string>
#include <vector>

#include "core/Volume.h"
#include "core/mpr/ReslicePlane.h"
#include "core/mpr/SliceImage.h"

namespace cardio {

// How far an image falls short of the field's extreme (a MIP below, a MinIP above it).
struct ExtremeError {
  int pixels = 0;            // pixels checked
  double belowFraction = 0;  // of them, short by more than 0.01 HU
  double medianDeficit = 0;  // HU, over those short by more than 0.01 HU (0 when none)
  double maxDeficit = 0;     // HU
  double maxExcess = 0;      // HU beyond the brute force's own bound (rounding: ~0)
};

ExtremeError extremeError(const Volume& volume, const ReslicePlane& plane, double slabMm,
                          bool maximum, const SliceImage& image, int stride);

struct MprExtremeConfig {
  // Our phantom on the grid where the sampled MIP was seen short (issue 17): 1.7 x 1.7 x 2.5 mm.
  std::string input = "phantom:dims=118x118x80,spacing=1.7x1.7x2.5,phases=1";
  double slabMm = 7.0;      // centred on a voxel centre: three voxel planes inside
  double spacingMm = 0.85;  // pixel spacing of the views (half a voxel)
  int size = 236;           // 200 mm across
  int stride = 4;           // every 4th pixel of both axes checked against brute force
  int repeats = 7;
  int threads = 2;
  bool gpu = true;
};

struct MprExtremeRecord {
  std::string view;  // "axial" (through a voxel centre) or "oblique" (normal (0.3, 0.2, 1))
  std::string mode;  // "mip" or "minip"
  std::string path;  // "cpu", "cpu-sampled", "gpu", "gpu-sampled"
  double ms = 0;     // median of `repeats`, the paths timed in turn in every round
  ExtremeError error;
};

// Throws std::invalid_argument for a bad configuration, std::runtime_error for a missing GL.
std::vector<MprExtremeRecord> runMprExtremes(
    const MprExtremeConfig& config, const std::function<void(const MprExtremeRecord&)>& onRow);

// ms of `path` over ms of its "-sampled" baseline for the same view and mode; 0 when missing.
double exactOverSampled(const std::vector<MprExtremeRecord>& rows, const std::string& view,
                        const std::string& mode, const std::string& path);

}  // namespace cardio
