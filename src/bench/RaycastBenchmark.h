#pragma once
// `bench --suite raycast|quick`: every mapper swept over the sampling step on the same data,
// camera orbit and window, each image measured against the converged reference rendered once
// per view, so speed is always reported with its error (DESIGN.md "Accuracy and speed"). Then,
// per mapper, bisection on the step with real renders narrows the bracket around the error
// bound (MatchedError), so the speed ratios are taken at equal error, found by search.
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "bench/BenchmarkRecord.h"
#include "io/volume/NanPolicy.h"

namespace cardio {

struct BenchmarkDataset {
  std::string name;   // e.g. "phantom", "head"
  std::string input;  // an INPUT for loadSeries: "phantom:...", a file or folder
  NanPolicy nan = NanPolicy::Replace;
};

struct RaycastSuiteConfig {
  std::string suite = "raycast";
  std::vector<BenchmarkDataset> datasets;
  std::vector<std::string> presets{"cardiac", "bone"};
  std::vector<std::string> mappers;  // empty: every mapper but the reference
  std::vector<double> steps{4, 2, 1, 0.5, 0.25};
  int width = 800, height = 800;
  int views = 4;    // camera orbit: azimuths evenly over 360 degrees at elevation -20
  int repeats = 3;  // timed renders per view; the median counts
  // The same settings for every mapper that has the knob: jitter on, and early ray termination
  // at VTK 9.1 GPU's fixed 1 - 1/255 (vtk-cpu stops at its own fixed 1 - 255/32767; 3dtm never).
  bool jitter = true;
  double earlyTermination = 1.0 - 1.0 / 255.0;
  double rmseBound = 1.0;  // the matched-error bound, 0..255 scale
  int searchSteps = 3;     // bisections of the step per bound (a factor-2 bracket to 2^(1/8))
  std::vector<std::pair<std::string, std::string>> pairs{{"hwrc", "vtk-gpu"},
                                                         {"softrc", "vtk-cpu"}};

  static RaycastSuiteConfig quick();
  static RaycastSuiteConfig full(const std::string& headCtPath);
};

// The jitter ("on", "off", "none") and early termination a mapper runs with under `config`.
BenchmarkRecord mapperSettings(const std::string& mapper, const RaycastSuiteConfig& config);

// Runs the sweep and the search; `onRecord` sees each record as it is measured and `progress`
// gets one line of what is being done. Throws std::invalid_argument for an unknown mapper or
// preset.
std::vector<BenchmarkRecord> runRaycastSuite(
    const RaycastSuiteConfig& config, const std::function<void(const BenchmarkRecord&)>& onRecord,
    const std::function<void(const std::string&)>& progress);

}  // namespace cardio
