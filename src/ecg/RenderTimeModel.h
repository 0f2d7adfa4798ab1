#pragma once
// The render time of one frame for the simulated clock: t = (a + b / step) r^2 (per-ray cost
// plus samples per ray, both per pixel, r the resolution scale), times (1 + e) with e drawn
// uniformly in +-noise per frame, seeded. The default a, b are fitted to hwrc's measured frame
// times on this machine's GL (llvmpipe, 192^3 phantom, 800x800; docs/BENCHMARKS.md): 128 ms at
// step 0.5, 226 ms at 0.25, 423 ms at 0.125 voxel; the fit gives 29.7 ms + 49.2 ms / step.
#include <cstdint>
#include <random>

namespace cardio {

class RenderTimeModel {
 public:
  // Throws std::invalid_argument for a negative cost or a noise outside [0, 0.5).
  RenderTimeModel(double perRayS = 0.0297, double perStepS = 0.0492, double noise = 0.05,
                  std::uint64_t seed = 1);

  double expectedS(double step, double resolution = 1) const;  // noise-free
  double drawS(double step, double resolution = 1);            // one frame

 private:
  double perRayS_, perStepS_, noise_;
  std::mt19937_64 engine_;
};

}  // namespace cardio
