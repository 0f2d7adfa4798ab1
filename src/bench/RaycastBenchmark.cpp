#include "bench/RaycastBenchmark.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "bench/MatchedError.h"
#include "core/ImageError.h"
#include "core/Median.h"
#include "io/volume/SeriesLoader.h"
#include "render/OffscreenRender.h"
#include "io/PresetLibrary.h"

namespace cardio {

RaycastSuiteConfig RaycastSuiteConfig::quick() {
  RaycastSuiteConfig c;
  c.suite = "quick";
  // A smoke run, under a minute on the loaded 2-core machine: the default phantom at one view
  // and 128x128, where hwrc, softrc and vtk-gpu all reach 1/255 (vtk-cpu does not on any
  // phantom: its floor is 7-23/255; 3dtm reaches it but costs as much as the rest together).
  c.datasets = {{"phantom", "phantom:phases=1"}};
  c.presets = {"cardiac"};
  c.mappers = {"hwrc", "softrc", "vtk-gpu"};
  c.pairs = {{"hwrc", "vtk-gpu"}};
  c.steps = {1, 0.5, 0.25, 0.125};
  c.width = c.height = 128;
  c.views = 1;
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
                        const RaycastSuiteConfig& config, RenderRequest request) {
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
  BenchmarkRecord r = mapperSettings(request.mapper, config);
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

// The steps each mapper is measured at, and what every measurement is checked against.
class SuiteRun {
 public:
  SuiteRun(const RaycastSuiteConfig& config, const std::string& name, const Volume& volume,
           const TransferFunction& tf, const std::vector<ViewSpec>& views,
           const std::vector<RgbaImage>& refs,
           const std::function<void(const BenchmarkRecord&)>& onRecord,
           const std::function<void(const std::string&)>& progress,
           std::vector<BenchmarkRecord>& records)
      : config_(config),
        name_(name),
        volume_(volume),
        tf_(tf),
        views_(views),
        refs_(refs),
        onRecord_(onRecord),
        progress_(progress),
        records_(records) {}

  void measureAt(const std::string& mapper, double step, bool search) {
    RenderRequest request;
    request.width = config_.width;
    request.height = config_.height;
    request.repeats = config_.repeats;
    request.jitter = config_.jitter;
    request.earlyTermination = config_.earlyTermination;
    request.mapper = mapper;
    request.step = step;
    progress_(name_ + ": " + mapper + (search ? " search step " : " step ") + std::to_string(step));
    BenchmarkRecord r = measure(volume_, tf_, views_, refs_, config_, request);
    r.suite = config_.suite;
    r.dataset = name_;
    r.preset = name_.substr(name_.rfind('/') + 1);
    r.search = search;
    onRecord_(r);
    records_.push_back(r);
  }

  // One bisection in log step between the coarsest step within `bound` and the next coarser
  // one; nothing when the bound is not bracketed.
  void bisect(const std::string& mapper, double bound) {
    const auto bracket = bracketError(records_, name_, mapper, bound);
    if (!bracket || !bracket->outside) return;
    measureAt(mapper, std::sqrt(bracket->within.step * bracket->outside->step), true);
  }

 private:
  const RaycastSuiteConfig& config_;
  const std::string name_;
  const Volume& volume_;
  const TransferFunction& tf_;
  const std::vector<ViewSpec>& views_;
  const std::vector<RgbaImage>& refs_;
  const std::function<void(const BenchmarkRecord&)>& onRecord_;
  const std::function<void(const std::string&)>& progress_;
  std::vector<BenchmarkRecord>& records_;
};

}  // namespace

BenchmarkRecord mapperSettings(const std::string& mapper, const RaycastSuiteConfig& config) {
  BenchmarkRecord r;
  r.jitter = config.jitter ? "on" : "off";
  r.earlyTermination = config.earlyTermination;
  if (mapper == "vtk-gpu") {
    r.earlyTermination = 1.0 - 1.0 / 255.0;  // fixed in VTK 9.1's shader
  } else if (mapper == "vtk-cpu") {
    r.jitter = "none";
    r.earlyTermination = 1.0 - 255.0 / 32767.0;  // fixed: remaining opacity < 0xff of 15 bits
  } else if (mapper == "3dtm") {
    r.jitter = "none";  // slices are not jittered; every slice is blended
    r.earlyTermination = 1.0;
  } else if (mapper == "reference") {
    r.jitter = "off";
    r.earlyTermination = 1.0;
  }
  return r;
}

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
      const TransferFunction tf = transferFunctionPreset(preset);
      const std::string name = dataset.name + "/" + preset;
      RenderRequest request;
      request.width = config.width;
      request.height = config.height;
      request.mapper = "reference";
      std::vector<RgbaImage> refs;
      for (const auto& view : views) {
        progress(name + ": reference view " + std::to_string(refs.size() + 1) + "/" +
                 std::to_string(views.size()));
        request.view = view;
        refs.push_back(renderImage(volume, tf, request));
      }
      SuiteRun run(config, name, volume, tf, views, refs, onRecord, progress, records);
      // Step-major, and the search one bisection per mapper in turn: on a shared machine a
      // change of load then falls on every mapper alike rather than on one mapper's sweep.
      for (double step : config.steps)
        for (const auto& mapper : mappers) run.measureAt(mapper, step, false);
      for (int i = 0; i < config.searchSteps; ++i)
        for (const auto& mapper : mappers) run.bisect(mapper, config.rmseBound);
      // A pair with a mapper that never reaches the bound is compared at the tightest error
      // both reach: search both there too.
      for (const auto& [a, b] : config.pairs) {
        const auto error = comparisonError(records, name, a, b, config.rmseBound);
        if (!error || *error == config.rmseBound) continue;
        for (int i = 0; i < config.searchSteps; ++i) {
          run.bisect(a, *error);
          run.bisect(b, *error);
        }
      }
    }
  }
  return records;
}

}  // namespace cardio
