#pragma once
// One benchmark measurement: a mapper at one setting on one data set, with its error against
// the converged reference (MatchedError turns them into speed ratios at equal error).
#include <string>
#include <vector>

namespace cardio {

struct BenchmarkRecord {
  std::string suite, dataset, mapper, preset;
  double step = 0;  // voxels of the smallest spacing
  int width = 0, height = 0;
  double ms = 0;    // median wall time per frame
  double rmse = 0;  // vs the converged reference, 0..255 scale
  double maxErr = 0;
  double psnr = 0;
  double samplesPerSecond = 0;  // 0 when not measured
  // The settings the mapper actually ran with: jitter "on", "off" or "none" (no such knob),
  // early ray termination as the opacity a ray stops at (1: never).
  std::string jitter = "off";
  double earlyTermination = 1.0;
  bool search = false;  // measured by the matched-error search, not the step sweep

  double fps() const { return ms > 0 ? 1000.0 / ms : 0.0; }
  std::string toJson() const;  // one line, keys per the contract
};

// The records among the JSON lines of an earlier `bench --json` run (summary lines skipped).
// Throws std::invalid_argument naming the file and line when one is not a record.
std::vector<BenchmarkRecord> readBenchmarkRecords(const std::string& path);

}  // namespace cardio
