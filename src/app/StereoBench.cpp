// `bench --suite stereo`: the options and one table row or JSON line per output.
#include "StereoBench.h"

#include <cstdio>
#include <iostream>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "SizeOption.h"
#include "bench/StereoBenchmark.h"

namespace cardio {

int runStereoBench(const ArgParser& args, bool json) {
  StereoSuiteConfig c;
  if (auto size = args.value("size")) {
    const Size s = parseSize(*size, 8, 8192);
    c.width = s.width;
    c.height = s.height;
  }
  c.repeats = args.integer("repeats", c.repeats);
  try {
    c.stereo.preset = parseStereoPreset(args.value("stereo-preset", "physical"));
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--stereo-preset: ") + e.what());
  }
  const auto records =
      runStereoSuite(c, [](const std::string& line) { std::cerr << "bench: " << line << "\n"; });
  if (!json)
    std::printf("%-14s %9s %9s %8s %7s %9s %10s %7s\n", "output", "ms render", "ms compose", "fps",
                "ratio", "rmse left", "rmse right", "uploads");
  for (const StereoRecord& r : records) {
    if (json)
      std::cout
          << nlohmann::json{{"suite", "stereo"},
                            {"mapper", c.mapper},
                            {"output", r.output},
                            {"size", std::to_string(c.width) + "x" + std::to_string(c.height)},
                            {"ms_render", r.msRender},
                            {"ms_compose", r.msCompose},
                            {"fps", r.fps()},
                            {"ratio", r.ratio},
                            {"rmse_left", r.rmseLeft},
                            {"rmse_right", r.rmseRight},
                            {"uploads", r.uploads}}
                 .dump()
          << std::endl;
    else
      std::printf("%-14s %9.2f %10.2f %8.2f %7.3f %9.3f %10.3f %7d\n", r.output.c_str(), r.msRender,
                  r.msCompose, r.fps(), r.ratio, r.rmseLeft, r.rmseRight, r.uploads);
  }
  return 0;
}

}  // namespace cardio
