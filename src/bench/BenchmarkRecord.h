#pragma once
// One benchmark measurement (a mapper at one setting on one data set) and the matched-error
// summary: each mapper's fastest setting whose error stays within a bound, so speed ratios are
// always quoted at equal image quality, never at equal nominal settings.
#include <optional>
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

  double fps() const { return ms > 0 ? 1000.0 / ms : 0.0; }
  std::string toJson() const;  // one line, keys per the contract
};

// The records among the JSON lines of an earlier `bench --json` run (summary lines skipped).
// Throws std::invalid_argument naming the file and line when one is not a record.
std::vector<BenchmarkRecord> readBenchmarkRecords(const std::string& path);

// The fastest record of `mapper` on `dataset` whose RMSE <= rmseLimit, if any.
std::optional<BenchmarkRecord> fastestWithin(const std::vector<BenchmarkRecord>& records,
                                             const std::string& dataset, const std::string& mapper,
                                             double rmseLimit);

// fps(a) / fps(b) at matched error, or nullopt when either never reaches the bound.
std::optional<double> matchedErrorRatio(const std::vector<BenchmarkRecord>& records,
                                        const std::string& dataset, const std::string& a,
                                        const std::string& b, double rmseLimit);

// The tightest RMSE bound both mappers reach on `dataset`: `preferred` when both get within it,
// else the larger of their best errors (a mapper that never converges to the reference, as
// VTK's fixed-point raycaster on the phantom, is still compared at an error it does reach).
std::optional<double> commonRmseBound(const std::vector<BenchmarkRecord>& records,
                                      const std::string& dataset, const std::string& a,
                                      const std::string& b, double preferred);

}  // namespace cardio
