#include "bench/BenchmarkRecord.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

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

std::vector<BenchmarkRecord> readBenchmarkRecords(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(path + ": cannot open");
  std::vector<BenchmarkRecord> records;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.empty()) continue;
    try {
      const auto j = nlohmann::json::parse(line);
      if (j.value("summary", false)) continue;
      BenchmarkRecord r;
      r.suite = j.at("suite");
      r.dataset = j.at("dataset");
      r.mapper = j.at("mapper");
      r.preset = j.value("preset", "");
      r.step = j.at("step");
      if (std::sscanf(j.at("size").get<std::string>().c_str(), "%dx%d", &r.width, &r.height) != 2)
        throw std::invalid_argument("bad size");
      r.ms = j.at("ms");
      r.rmse = j.at("rmse");
      r.maxErr = j.at("max_err");
      r.psnr = j.at("psnr").is_number() ? j.at("psnr").get<double>() : INFINITY;
      r.samplesPerSecond = j.value("samples_per_s", 0.0);
      records.push_back(r);
    } catch (const std::exception& e) {
      throw std::invalid_argument(path + ": line " + std::to_string(n) +
                                  " is not a benchmark record (" + e.what() + ")");
    }
  }
  return records;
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
