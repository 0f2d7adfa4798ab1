#include "ecg/DetectionScore.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace cardio {
namespace {

std::vector<double> scored(const std::vector<double>& times, double fromS, double toS,
                           const char* what) {
  if (!std::is_sorted(times.begin(), times.end()))
    throw std::invalid_argument(std::string("beat comparison: ") + what +
                                " beats are not in time "
                                "order");
  std::vector<double> kept;
  for (double t : times)
    if (t >= fromS && t <= toS) kept.push_back(t);
  return kept;
}

}  // namespace

DetectionScore DetectionScore::compare(const std::vector<double>& referenceS,
                                       const std::vector<double>& detectedS, double windowS,
                                       double fromS, double toS) {
  if (!(windowS > 0))
    throw std::invalid_argument("beat comparison: the match window must be positive");
  const std::vector<double> ref = scored(referenceS, fromS, toS, "reference");
  const std::vector<double> det = scored(detectedS, fromS, toS, "detected");

  struct Pair {
    double error;
    std::size_t r, d;
  };
  std::vector<Pair> pairs;
  std::size_t lo = 0;
  for (std::size_t r = 0; r < ref.size(); ++r) {
    while (lo < det.size() && det[lo] < ref[r] - windowS) ++lo;
    for (std::size_t d = lo; d < det.size() && det[d] <= ref[r] + windowS; ++d)
      pairs.push_back({std::abs(det[d] - ref[r]), r, d});
  }
  std::stable_sort(pairs.begin(), pairs.end(),
                   [](const Pair& a, const Pair& b) { return a.error < b.error; });
  std::vector<bool> refUsed(ref.size()), detUsed(det.size());
  std::vector<double> errors;
  for (const Pair& p : pairs) {
    if (refUsed[p.r] || detUsed[p.d]) continue;
    refUsed[p.r] = detUsed[p.d] = true;
    errors.push_back(p.error);
  }

  DetectionScore s;
  s.truePositives = errors.size();
  s.falseNegatives = ref.size() - errors.size();
  s.falsePositives = det.size() - errors.size();
  if (!ref.empty()) s.sensitivity = static_cast<double>(s.truePositives) / ref.size();
  if (!det.empty()) s.positivePredictivity = static_cast<double>(s.truePositives) / det.size();
  if (s.sensitivity + s.positivePredictivity > 0)
    s.f1 = 2 * s.sensitivity * s.positivePredictivity / (s.sensitivity + s.positivePredictivity);
  if (!errors.empty()) {
    std::sort(errors.begin(), errors.end());
    const std::size_t n = errors.size();
    s.medianTimingErrorS = n % 2 ? errors[n / 2] : (errors[n / 2 - 1] + errors[n / 2]) / 2;
    s.maxTimingErrorS = errors.back();
  }
  return s;
}

}  // namespace cardio
