// `bench --suite multires`: the options and one table row or JSON line per VOI size, n and
// adjustment.
#include "MultiresBench.h"

#include <cstdio>
#include <iostream>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "SizeOption.h"
#include "bench/MultiresBenchmark.h"

namespace cardio {

int runMultiresBench(const ArgParser& args, bool json) {
  MultiresSuiteConfig config;
  if (auto phantom = args.value("phantom"))
    config.input = "phantom:" + *phantom + (phantom->empty() ? "" : ",") + "phases=1";
  if (auto size = args.value("size")) {
    const Size s = parseSize(*size, 8, 8192);
    config.width = s.width;
    config.height = s.height;
  }
  config.repeats = args.integer("repeats", config.repeats);
  config.mapper = args.value("mappers", config.mapper);
  config.picture = args.value("plot", "");
  if (!json)
    std::printf("%5s %2s %-7s %8s %8s %7s %7s %8s %8s %8s %8s\n", "voi", "n", "adjust", "fps",
                "uniform", "speedup", "samples", "rmse_voi", "rmse_ctx", "voi_ref", "uni_ref");
  runMultiresSuite(
      config,
      [&](const MultiresRecord& r) {
        if (json)
          std::cout << nlohmann::json{{"suite", "multires"},
                                      {"mapper", config.mapper},
                                      {"voi_fraction", r.voiFraction},
                                      {"n", r.n},
                                      {"adjust", r.adjust},
                                      {"lambda", r.lambda},
                                      {"fps", r.fps()},
                                      {"uniform_fps", 1000.0 / r.uniformMs},
                                      {"speedup", r.speedup()},
                                      {"sample_estimate", r.sampleEstimate},
                                      {"rmse_voi", r.rmseVoi},
                                      {"rmse_context", r.rmseContext},
                                      {"rmse_voi_reference", r.rmseVoiReference},
                                      {"uniform_rmse_voi_reference", r.uniformRmseVoiReference},
                                      {"voi_pixels", r.voiPixels},
                                      {"context_pixels", r.contextPixels}}
                           .dump()
                    << std::endl;
        else
          std::printf("%5.2f %2d %-7s %8.2f %8.2f %7.2f %7.2f %8.3f %8.3f %8.3f %8.3f\n",
                      r.voiFraction, r.n, r.adjust.c_str(), r.fps(), 1000.0 / r.uniformMs,
                      r.speedup(), r.sampleEstimate, r.rmseVoi, r.rmseContext, r.rmseVoiReference,
                      r.uniformRmseVoiReference);
      },
      [](const std::string& line) { std::cerr << "bench: " << line << "\n"; });
  return 0;
}

}  // namespace cardio
