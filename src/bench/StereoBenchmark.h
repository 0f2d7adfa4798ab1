#pragma once
// `bench --suite stereo`: what stereo costs (paper 3.5 lost about 50 %). For each output (left
// and right eye pair, anaglyph, sbs, sbs-half, interlaced) one mapper renders both eyes through
// the stereo rig with one set of textures, then the eyes are composed; its fps is set against
// the mono frame's, measured side by side in the same run (interleaved rounds, medians). Each
// eye is measured against the converged reference rendered through the same eye camera, the mono
// frame against the mono reference. Two more rows, mono+multires and pair+multires, add dynamic
// multiresolution (VOI 30 %, n = 3, exact) to both, their ratio taken between them.
#include <functional>
#include <string>
#include <vector>

#include "render/StereoCamera.h"

namespace cardio {

struct StereoSuiteConfig {
  std::string input = "phantom:";
  std::string mapper = "hwrc";
  std::string preset = "cardiac";  // transfer function
  int width = 400, height = 400;   // each eye (and the anaglyph, sbs-half, interlaced output)
  double step = 0.5;
  int rounds = 5;         // interleaved rounds; each renders every row once (median of the rounds)
  int repeats = 3;        // timed renders per row and round (their median)
  StereoSettings stereo;  // physical preset, 65 mm, zero parallax at the volume centre
};

struct StereoRecord {
  // mono, pair, anaglyph, sbs, sbs-half, interlaced, mono+multires, pair+multires
  std::string output;
  double msRender = 0;   // mono: one frame; stereo: both eyes
  double msCompose = 0;  // StereoComposer (0 for mono and pair)
  double ratio = 0;      // (stereo fps) / (mono fps, with the same multiresolution); 1 for mono
  double rmseLeft = 0, rmseRight = 0;  // 0..255 over the footprint; mono: both its own
  int uploads = -1;  // the mapper's 3D texture uploads for the whole row (-1: none kept)

  double ms() const { return msRender + msCompose; }
  double fps() const { return ms() > 0 ? 1000.0 / ms() : 0.0; }
};

// Throws std::invalid_argument for bad sizes or counts and what loadSeries and renderTimed throw.
std::vector<StereoRecord> runStereoSuite(const StereoSuiteConfig& config,
                                         const std::function<void(const std::string&)>& progress);

}  // namespace cardio
