#include "MprBench.h"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "bench/MprBenchmark.h"

namespace cardio {

namespace {

nlohmann::json rowJson(const MprRecord& r) {
  return {{"suite", "mpr"},      {"view", r.view}, {"slab", r.slab},
          {"path", r.path},      {"ms", r.ms},     {"max_abs_hu_vs_vtk", r.maxDiffVsVtk},
          {"samples", r.samples}};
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
  if (!json)
    std::printf("%-8s %-5s %-11s %8s %8s %16s\n", "view", "slab", "path", "samples", "ms",
                "max|HU| vs vtk");
  const MprSuiteResult result = runMprSuite(
      config,
      [&](const MprRecord& r) {
        if (json)
          std::cout << rowJson(r).dump() << std::endl;
        else
          std::printf("%-8s %-5s %-11s %8d %8.2f %16.4g\n", r.view.c_str(), r.slab.c_str(),
                      r.path.c_str(), r.samples, r.ms, r.maxDiffVsVtk);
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
  if (json) std::cout << ratios.dump() << std::endl;
  return 0;
}

}  // namespace cardio
