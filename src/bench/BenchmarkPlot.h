#pragma once
// The plots the benchmark suites write for docs/BENCHMARKS.md: speed against error, one line per
// renderer on log axes, and grouped bars (one bar per series in each category, e.g. static and
// dynamic fps per mapper). Drawn by VTK's chart classes into an offscreen window (needs X/Xvfb).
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
// Bars: series[s].y[c] is the height of series s in category c (x is ignored); the x axis is
// labelled with `categories`; spec.logX is ignored. Throws as writeBenchmarkPlot.
void writeBenchmarkBars(const std::vector<std::string>& categories,
                        const std::vector<PlotSeries>& series, const PlotSpec& spec,
                        const std::string& pngPath);

}  // namespace cardio
