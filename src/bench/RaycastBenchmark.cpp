#include "bench/RaycastBenchmark.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "core/ImageError.h"
#include "io/SeriesLoader.h"
#include "render/OffscreenRender.h"

namespace cardio {

RaycastSuiteConfig RaycastSuiteConfig::quick() {
  RaycastSuiteConfig c;
  c.suite = "quick";
  c.datasets = {{"phantom64", "phantom:size=64,phases=1"}};
  c.presets = {"cardiac"};
  c.steps = {2, 1, 0.5};
  c.width = c.height = 128;
  c.views = 2;
  c.repeats = 1;
  return c;
}

RaycastSuiteConfig RaycastSuiteConfig::full(const std::string& headCtPath) {
  RaycastSuiteConfig c;
  c.datasets = {{"phantom", "phantom:phases=1"},
                {"phantom512", "phantom:dims=512x512x256,phases=1"}};
  if (std::filesystem::exists(headCtPath)) c.datasets.push_back({"head", headCtPath});
  return c;
}

namespace {

std::vector<ViewSpec> orbit(int views) {
  std::vector<ViewSpec> out;
  for (int v = 0; v < views; ++v) {
    ViewSpec s;
    s.azimuth = 30.0 + 360.0 * v / views;
    s.elevation = -20.0;
    out.push_back(s);
  }
  return out;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::vector<std::string> benchmarkedMappers(const RaycastSuiteConfig& config) {
  if (!config.mappers.empty()) return config.mappers;
  std::vector<std::string> names;
  for (const auto& name : mapperNames())
    if (name != "reference" && name != "exact") names.push_back(name);
  return names;
}

// One mapper at one step over the whole orbit, measured against the per-view references.
BenchmarkRecord measure(const Volume& volume, const TransferFunction& tf,
                        const std::vector<ViewSpec>& views, const std::vector<RgbaImage>& refs,
                        RenderRequest request) {
  std::vector<double> ms;
  double sumSq = 0, maxErr = 0;
  std::size_t pixels = 0;
  for (std::size_t v = 0; v < views.size(); ++v) {
    request.view = views[v];
    const RenderResult result = renderTimed(volume, tf, request);
    ms.push_back(result.milliseconds);
    // Every mapper is measured as an 8-bit display shows it (VTK's can only be read back so).
    const ImageError e = ImageError::footprint(result.image.quantized8(), refs[v]);
    sumSq += e.rmse * e.rmse * e.pixels;
    pixels += e.pixels;
    maxErr = std::max(maxErr, e.maxAbs);
  }
  BenchmarkRecord r;
  r.mapper = request.mapper;
  r.step = request.step;
  r.width = request.width;
  r.height = request.height;
  r.ms = median(ms);
  r.rmse = pixels ? std::sqrt(sumSq / pixels) : 0.0;
  r.maxErr = maxErr;
  r.psnr = r.rmse > 0 ? 20.0 * std::log10(255.0 / r.rmse) : INFINITY;
  return r;
}

}  // namespace

std::vector<BenchmarkRecord> runRaycastSuite(
    const RaycastSuiteConfig& config, const std::function<void(const BenchmarkRecord&)>& onRecord,
    const std::function<void(const std::string&)>& progress) {
  const auto mappers = benchmarkedMappers(config);
  for (const auto& m : mappers)
    if (!mapperTable().count(m)) throw std::invalid_argument("bench: unknown mapper '" + m + "'");
  const auto views = orbit(config.views);
  std::vector<BenchmarkRecord> records;
  for (const auto& dataset : config.datasets) {
    progress("loading " + dataset.name + " (" + dataset.input + ")");
    const PhaseSeries series = loadSeries(dataset.input, dataset.nan);
    const Volume& volume = series.phase(0).volume;
    for (const auto& preset : config.presets) {
      const TransferFunction tf = TransferFunction::preset(preset);
      RenderRequest request;
      request.width = config.width;
      request.height = config.height;
      request.repeats = config.repeats;
      request.mapper = "reference";
      std::vector<RgbaImage> refs;
      for (const auto& view : views) {
        progress(dataset.name + "/" + preset + ": reference view " +
                 std::to_string(refs.size() + 1) + "/" + std::to_string(views.size()));
        request.view = view;
        refs.push_back(renderImage(volume, tf, request));
      }
      for (const auto& mapper : mappers)
        for (double step : config.steps) {
          request.mapper = mapper;
          request.step = step;
          progress(dataset.name + "/" + preset + ": " + mapper + " step " + std::to_string(step));
          BenchmarkRecord r = measure(volume, tf, views, refs, request);
          r.suite = config.suite;
          r.dataset = dataset.name + "/" + preset;
          r.preset = preset;
          onRecord(r);
          records.push_back(r);
        }
    }
  }
  return records;
}

}  // namespace cardio
