#pragma once
// Speed against error, one line per renderer, on log axes: the plot every benchmark suite writes
// for docs/BENCHMARKS.md. Drawn by VTK's chart classes into an offscreen window (needs X/Xvfb).
#include <string>
#include <vector>

namespace cardio {

struct PlotSeries {
  std::string name;
  std::vector<double> x, y;  // one point per setting, e.g. RMSE (1/255) and fps
};

struct PlotSpec {
  std::string title, xLabel, yLabel;
  bool logX = true, logY = true;
  int width = 900, height = 600;
};

// Throws std::runtime_error naming `pngPath` when it cannot be written.
void writeBenchmarkPlot(const std::vector<PlotSeries>& series, const PlotSpec& spec,
                        const std::string& pngPath);

}  // namespace cardio
