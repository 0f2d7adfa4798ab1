#include "bench/BenchmarkRecord.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace cardio {

std::string BenchmarkRecord::toJson() const {
  nlohmann::json j = {{"suite", suite},
                      {"dataset", dataset},
                      {"mapper", mapper},
                      {"preset", preset},
                      {"step", step},
                      {"size", std::to_string(width) + "x" + std::to_string(height)},
                      {"ms", ms},
                      {"fps", fps()},
                      {"rmse", rmse},
                      {"max_err", maxErr},
                      {"psnr", psnr},
                      {"jitter", jitter},
                      {"ert", earlyTermination},
                      {"search", search}};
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
      r.jitter = j.value("jitter", "off");
      r.earlyTermination = j.value("ert", 1.0);
      r.search = j.value("search", false);
      records.push_back(r);
    } catch (const std::exception& e) {
      throw std::invalid_argument(path + ": line " + std::to_string(n) +
                                  " is not a benchmark record (" + e.what() + ")");
    }
  }
  return records;
}

}  // namespace cardio
