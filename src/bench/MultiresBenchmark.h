#pragma once
// `bench --suite multires`: dynamic multiresolution (paper 3.4, Fig. 12) measured. For each VOI
// size (a box centred on the volume holding that fraction of it) and each n, one mapper renders
// the uniform small-step image and then the multiresolution image with each context adjustment
// (none, lambda, exact), side by side in one run, so the speed-up is a ratio of neighbouring
// timings. Uniformity is RMSE against the uniform image over two screen regions: the VOI region
// (pixels whose ray meets the VOI box) and the context (the rest of the volume's footprint); in
// the VOI region also against the converged reference, beside the uniform image's own error.
// HWRC is timed in one window whose mapper switches settings frame by frame (uniforms only).
#include <functional>
#include <string>
#include <vector>

#include "core/raycast/RaycastDefaults.h"
#include "core/raycast/VoiStepPolicy.h"
#include "render/CameraSetup.h"

namespace cardio {

struct MultiresSuiteConfig {
  std::string input = "phantom:phases=1";  // an INPUT for loadSeries; its phase 0 is drawn
  std::string preset = "cardiac";
  std::string mapper = "hwrc";  // hwrc or softrc
  int width = 400, height = 400;
  double step = kDefaultStepVoxels;  // the small step ŝ, voxels
  std::vector<double> fractions{0.1, 0.3, 0.6};
  std::vector<int> ns{2, 3, 4};
  double lambda = VoiStepPolicy::kPaperLambda;
  int repeats = 3;  // timed renders per image; the median counts
  ViewSpec view;
  // PNG of the Fig. 12-style picture (none, lambda, exact, uniform side by side at
  // pictureFraction and pictureN, the VOI's outline in yellow, below them each one's difference
  // to the uniform image times 4); "" for none.
  std::string picture;
  double pictureFraction = 0.3;
  int pictureN = 3;
};

struct MultiresRecord {
  double voiFraction = 0;
  int n = 0;
  std::string adjust;                   // none, lambda, exact
  double lambda = 0;                    // the λ of the lambda rows, else 0
  double ms = 0, uniformMs = 0;         // median frame times, this image and its uniform neighbour
  double rmseVoi = 0, rmseContext = 0;  // against the uniform image, 0..255
  // In the VOI region against the converged reference: this image's and the uniform image's.
  double rmseVoiReference = 0, uniformRmseVoiReference = 0;
  std::size_t voiPixels = 0, contextPixels = 0;
  // The speed-up if time were proportional to the samples taken along rays crossing the whole
  // volume: 1 / (f + (1 − f) / n). Not a bound: rays ending early in front of the VOI shift the
  // samples towards the context; n is the bound.
  double sampleEstimate = 0;

  double fps() const { return ms > 0 ? 1000.0 / ms : 0.0; }
  double speedup() const { return ms > 0 ? uniformMs / ms : 0.0; }
};

// Throws std::invalid_argument for bad fractions, n or sizes, and what loading and the
// renderers throw.
std::vector<MultiresRecord> runMultiresSuite(
    const MultiresSuiteConfig& config, const std::function<void(const MultiresRecord&)>& onRecord,
    const std::function<void(const std::string&)>& progress);

}  // namespace cardio
