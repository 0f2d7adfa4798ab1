#pragma once
// `bench --suite raycast|quick`: every mapper swept over the sampling step on the same data,
// camera orbit and window, each image measured against the converged reference rendered once
// per view, so speed is always reported with its error (DESIGN.md "Accuracy and speed").
#include <functional>
#include <string>
#include <vector>

#include "bench/BenchmarkRecord.h"
#include "io/NanPolicy.h"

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

  static RaycastSuiteConfig quick();
  static RaycastSuiteConfig full(const std::string& headCtPath);
};

// Runs the sweep; `onRecord` sees each record as it is measured and `progress` gets one line of
// what is being done. Throws std::invalid_argument for an unknown mapper or preset.
std::vector<BenchmarkRecord> runRaycastSuite(
    const RaycastSuiteConfig& config, const std::function<void(const BenchmarkRecord&)>& onRecord,
    const std::function<void(const std::string&)>& progress);

}  // namespace cardio
