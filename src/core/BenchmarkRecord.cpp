#include "core/BenchmarkRecord.h"

#include <algorithm>

#include <nlohmann/json.hpp>

namespace cardio {

std::string BenchmarkRecord::toJson() const {
  nlohmann::json j = {
      {"suite", suite},   {"dataset", dataset},
      {"mapper", mapper}, {"preset", preset},
      {"step", step},     {"size", std::to_string(width) + "x" + std::to_string(height)},
      {"ms", ms},         {"fps", fps()},
      {"rmse", rmse},     {"max_err", maxErr},
      {"psnr", psnr}};
  if (samplesPerSecond > 0) j["samples_per_s"] = samplesPerSecond;
  return j.dump();
}

std::optional<BenchmarkRecord> fastestWithin(const std::vector<BenchmarkRecord>& records,
                                             const std::string& dataset, const std::string& mapper,
                                             double rmseLimit) {
  std::optional<BenchmarkRecord> best;
  for (const auto& r : records)
    if (r.dataset == dataset && r.mapper == mapper && r.rmse <= rmseLimit && r.ms > 0 &&
        (!best || r.ms < best->ms))
      best = r;
  return best;
}

std::optional<double> matchedErrorRatio(const std::vector<BenchmarkRecord>& records,
                                        const std::string& dataset, const std::string& a,
                                        const std::string& b, double rmseLimit) {
  const auto fa = fastestWithin(records, dataset, a, rmseLimit);
  const auto fb = fastestWithin(records, dataset, b, rmseLimit);
  if (!fa || !fb) return std::nullopt;
  return fa->fps() / fb->fps();
}

std::optional<double> commonRmseBound(const std::vector<BenchmarkRecord>& records,
                                      const std::string& dataset, const std::string& a,
                                      const std::string& b, double preferred) {
  std::optional<double> bestA, bestB;
  for (const auto& r : records) {
    if (r.dataset != dataset || r.ms <= 0 || (r.mapper != a && r.mapper != b)) continue;
    auto& best = r.mapper == a ? bestA : bestB;
    if (!best || r.rmse < *best) best = r.rmse;
  }
  if (!bestA || !bestB) return std::nullopt;
  return std::max({preferred, *bestA, *bestB});
}

}  // namespace cardio
