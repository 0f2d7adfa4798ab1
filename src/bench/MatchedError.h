#pragma once
// Speed at equal error: for each mapper the frame rate at which its RMSE against the reference
// meets a bound. The bound lies between two measured steps (the coarsest step within it and the
// next coarser one, outside it); the fps there is interpolated linearly in log fps against log
// RMSE between those two records. RaycastBenchmark first narrows that bracket by bisection on
// the step with real renders, so the interpolation spans a few percent of step. A mapper whose
// error never gets down to the bound "does not reach" it; a pair with such a mapper is compared
// at the tightest error both reach instead.
#include <optional>
#include <string>
#include <vector>

#include "bench/BenchmarkRecord.h"

namespace cardio {

// A mapper on its error floor counts as reaching this much above the floor (RMSE on a plateau
// varies by ~1 % from step to step; without the margin only its slowest step would count).
constexpr double kFloorMargin = 0.02;

struct ErrorBracket {
  BenchmarkRecord within;                  // the coarsest measured step with RMSE <= the bound
  std::optional<BenchmarkRecord> outside;  // the next coarser measured step (RMSE > the bound)
};

// nullopt when no record of `mapper` on `dataset` meets the bound.
std::optional<ErrorBracket> bracketError(const std::vector<BenchmarkRecord>& records,
                                         const std::string& dataset, const std::string& mapper,
                                         double bound);

struct MatchedPoint {
  double rmse = 0;         // the error it is taken at
  double fps = 0;          // interpolated (log fps against log RMSE) between the bracket's records
  double step = 0;         // voxels, interpolated the same way in log step
  double maxErr = 0;       // max error of the bracket's record within the bound
  bool bracketed = false;  // false: the coarsest measured step already meets the bound
};

std::optional<MatchedPoint> pointAtError(const std::vector<BenchmarkRecord>& records,
                                         const std::string& dataset, const std::string& mapper,
                                         double bound);

// The smallest RMSE measured for `mapper` on `dataset`.
std::optional<double> errorFloor(const std::vector<BenchmarkRecord>& records,
                                 const std::string& dataset, const std::string& mapper);

// `bound` when both mappers reach it, else the larger floor plus kFloorMargin: the tightest
// error both reach. nullopt when either mapper has no record.
std::optional<double> comparisonError(const std::vector<BenchmarkRecord>& records,
                                      const std::string& dataset, const std::string& a,
                                      const std::string& b, double bound);

struct MatchedRatio {
  std::string a, b;
  double bound = 0;  // the error asked for
  double rmse = 0;   // the error the ratio is taken at (bound, or the tightest common error)
  std::vector<std::string> notReaching;  // of a and b, those whose floor is above the bound
  MatchedPoint pointA, pointB;
  double ratio = 0;  // pointA.fps / pointB.fps
};

std::optional<MatchedRatio> matchedRatio(const std::vector<BenchmarkRecord>& records,
                                         const std::string& dataset, const std::string& a,
                                         const std::string& b, double bound);

}  // namespace cardio
