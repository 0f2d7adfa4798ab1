#include "MprBench.h"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "bench/MprBenchmark.h"

namespace cardio {

namespace {

nlohmann::json errorJson(const ExtremeError& e) {
  return {{"pixels", e.pixels},
          {"below_fraction", e.belowFraction},
          {"median_deficit_hu", e.medianDeficit},
          {"max_deficit_hu", e.maxDeficit},
          {"max_excess_hu", e.maxExcess}};
}

nlohmann::json rowJson(const MprRecord& r) {
  nlohmann::json j = {{"suite", "mpr"},      {"view", r.view},
                      {"slab", r.slab},      {"path", r.path},
                      {"ms", r.ms},          {"max_abs_hu_vs_vtk", r.maxDiffVsVtk},
                      {"samples", r.samples}};
  if (r.error.pixels) j["vs_field_extreme"] = errorJson(r.error);
  return j;
}

nlohmann::json extremeJson(const MprExtremeRecord& r) {
  return {{"suite", "mpr"},
          {"extremes", true},
          {"view", r.view},
          {"mode", r.mode},
          {"path", r.path},
          {"ms", r.ms},
          {"vs_field_extreme", errorJson(r.error)}};
}

// "59.0 % short, median 0.30, max 12.1 HU" of an error, "" when none was measured.
std::string errorText(const ExtremeError& e) {
  if (!e.pixels) return "";
  char text[96];
  std::snprintf(text, sizeof text, "%5.1f %% short, median %.3g, max %.3g HU",
                100 * e.belowFraction, e.medianDeficit, e.maxDeficit);
  return text;
}

nlohmann::json cineJson(const MprCineRecord& r) {
  return {{"suite", "mpr"},
          {"cine", true},
          {"path", r.path},
          {"phases", r.phases},
          {"views", r.views},
          {"size", r.size},
          {"frames", r.frames},
          {"fps", r.fps},
          {"target_fps", r.targetFps},
          {"max_abs_hu_vs_other", r.maxDiffVsOther}};
}

}  // namespace

int runMprBench(const ArgParser& args, bool json) {
  MprSuiteConfig config;
  config.input = args.value("head", ".cache/samples/cranium/cranium.mhd");
  if (!std::filesystem::exists(config.input)) {
    if (args.has("head")) throw std::runtime_error("--head " + config.input + ": no such file");
    std::cerr << "bench: the head CT " << config.input
              << " is missing: its rows are left out (run scripts/fetch-sample-data.sh or give "
                 "--head PATH)\n";
    config.input.clear();
  }
  config.repeats = args.integer("repeats", config.repeats);
  config.cineFrames = args.integer("frames", config.cineFrames);
  if (auto phantom = args.value("phantom")) config.cineInput = "phantom:" + *phantom;
  config.extremes = MprExtremeConfig();
  if (!json)
    std::printf("%-8s %-5s %-11s %8s %8s %16s\n", "view", "slab", "path", "samples", "ms",
                "max|HU| vs vtk");
  const MprSuiteResult result = runMprSuite(
      config,
      [&](const MprRecord& r) {
        if (json)
          std::cout << rowJson(r).dump() << std::endl;
        else
          std::printf("%-8s %-5s %-11s %8d %8.2f %16.4g  %s\n", r.view.c_str(), r.slab.c_str(),
                      r.path.c_str(), r.samples, r.ms, r.maxDiffVsVtk, errorText(r.error).c_str());
        std::fflush(stdout);
      },
      [&](const MprExtremeRecord& r) {
        if (json)
          std::cout << extremeJson(r).dump() << std::endl;
        else
          std::printf("extremes %-8s %-5s %-11s %8.2f ms  vs the field: %s\n", r.view.c_str(),
                      r.mode.c_str(), r.path.c_str(), r.ms, errorText(r.error).c_str());
        std::fflush(stdout);
      },
      [&](const MprCineRecord& r) {
        if (json)
          std::cout << cineJson(r).dump() << std::endl;
        else
          std::printf(
              "cine %s: %d phases, %d views of %dx%d: %.2f frames/s (the heart plays "
              "%.1f), max|HU| vs the other path %.4g\n",
              r.path.c_str(), r.phases, r.views, r.size, r.size, r.fps, r.targetFps,
              r.maxDiffVsOther);
        std::fflush(stdout);
      },
      [](const std::string& line) { std::cerr << "bench: " << line << "\n"; });
  nlohmann::json ratios = {{"suite", "mpr"}, {"summary", true}};
  for (const char* view : {"axial", "oblique"})
    for (const char* slab : {"thin", "mip", "mean"})
      for (const char* path : {"cpu", "gpu"}) {
        const double x = speedupOverVtk(result.rows, view, slab, path);
        if (x <= 0) continue;
        const std::string key = std::string(path) + "_vs_vtk_" + view + "_" + slab;
        ratios[key] = x;
        if (!json) std::printf("%s / vtkImageReslice, %s %s: %.2fx\n", path, view, slab, x);
      }
  for (const char* view : {"axial", "oblique"}) {
    for (const char* mode : {"mip", "minip"})
      for (const char* path : {"cpu", "gpu"}) {
        const double x = exactOverSampled(result.extremes, view, mode, path);
        if (x <= 0) continue;
        ratios[std::string(path) + "_exact_over_sampled_" + view + "_" + mode] = x;
        if (!json)
          std::printf("%s exact / sampled, %s %s (1.7 x 1.7 x 2.5 mm): %.2fx the time\n", path,
                      view, mode, x);
      }
    for (const char* path : {"cpu", "gpu"}) {
      double exact = 0, sampled = 0;
      for (const MprRecord& r : result.rows)
        if (r.view == view && r.slab == "mip") {
          if (r.path == path) exact = r.ms;
          if (r.path == std::string(path) + "-sampled") sampled = r.ms;
        }
      if (exact <= 0 || sampled <= 0) continue;
      ratios[std::string(path) + "_exact_over_sampled_head_" + view + "_mip"] = exact / sampled;
      if (!json)
        std::printf("%s exact / sampled, %s MIP (head CT): %.2fx the time\n", path, view,
                    exact / sampled);
    }
  }
  if (json) std::cout << ratios.dump() << std::endl;
  return 0;
}

}  // namespace cardio
