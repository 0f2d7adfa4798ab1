#include "bench/InterpolationBenchmark.h"

#include <algorithm>
#include <stdexcept>

#include "core/ImageError.h"
#include "core/TemporalBlend.h"
#include "io/export/ImageFile.h"
#include "io/volume/SeriesLoader.h"
#include "render/OffscreenRender.h"
#include "io/PresetLibrary.h"

namespace cardio {

namespace {

void validate(const InterpolationSuiteConfig& c) {
  if (c.phases < 2 || c.phases > 100)
    throw std::invalid_argument("bench interpolation: phases must be 2..100");
  if (c.subdivisions < 2 || c.subdivisions > 16)
    throw std::invalid_argument("bench interpolation: subdivisions must be 2..16");
  if (c.width < 8 || c.height < 8 || c.width > 4096 || c.height > 4096)
    throw std::invalid_argument("bench interpolation: bad image size");
  if (!(c.step > 0)) throw std::invalid_argument("bench interpolation: step must be positive");
}

PhaseSeries phantomSeries(const InterpolationSuiteConfig& c, int phases) {
  return loadSeries("phantom:" + c.phantom + (c.phantom.empty() ? "" : ",") +
                    "phases=" + std::to_string(phases));
}

// The three frames of one time and the truth's, kept for the picture.
struct Frames {
  RgbaImage phase, blend, truth;
};

// Writes, left to right, phase k (interpolation off), the blend and the true heart; below them
// the first two's absolute difference to the truth, times 4.
void writePicture(const Frames& f, const std::string& path) {
  const int w = f.truth.width(), h = f.truth.height();
  RgbaImage out(3 * w, 2 * h);
  out.fill(0, 0, 0, 1);
  const RgbaImage* top[3] = {&f.phase, &f.blend, &f.truth};
  for (int col = 0; col < 3; ++col)
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const float* p = top[col]->pixel(x, y);
        float* upper = out.pixel(col * w + x, h + y);
        std::copy(p, p + 3, upper);
        if (col == 2) continue;
        const float* t = f.truth.pixel(x, y);
        float* lower = out.pixel(col * w + x, y);
        for (int ch = 0; ch < 3; ++ch) lower[ch] = std::min(1.0f, 4.0f * std::abs(p[ch] - t[ch]));
      }
  writeImage(out, path);
}

void summarize(const std::vector<InterpolationRecord>& records, int m, InterpolationSummary& s) {
  s = InterpolationSummary{};
  double count = 0;
  for (std::size_t j = 0; j < records.size(); ++j) {
    const InterpolationRecord& r = records[j];
    s.maxStepPhase = std::max(s.maxStepPhase, r.stepPhase);
    s.maxStepNearer = std::max(s.maxStepNearer, r.stepNearer);
    s.maxStepBlend = std::max(s.maxStepBlend, r.stepBlend);
    s.maxStepTruth = std::max(s.maxStepTruth, r.stepTruth);
    if (j % m == 0) continue;
    count += 1;
    s.huPhase += r.huPhase;
    s.huNearer += r.huNearer;
    s.huBlend += r.huBlend;
    s.imagePhase += r.imagePhase;
    s.imageNearer += r.imageNearer;
    s.imageBlend += r.imageBlend;
  }
  for (double* mean :
       {&s.huPhase, &s.huNearer, &s.huBlend, &s.imagePhase, &s.imageNearer, &s.imageBlend})
    *mean /= count;
}

}  // namespace

std::vector<InterpolationRecord> runInterpolationSuite(
    const InterpolationSuiteConfig& config,
    const std::function<void(const InterpolationRecord&)>& onRecord,
    const std::function<void(const std::string&)>& progress, InterpolationSummary& summary) {
  validate(config);
  const int n = config.phases, m = config.subdivisions;
  progress("generating the " + std::to_string(n) + "-phase series and its " +
           std::to_string(n * m) + "-phase truth");
  const PhaseSeries series = phantomSeries(config, n);
  const PhaseSeries truth = phantomSeries(config, n * m);
  const TransferFunction tf = transferFunctionPreset(config.preset);
  RenderRequest request;
  request.mapper = "hwrc";
  request.step = config.step;
  request.width = config.width;
  request.height = config.height;
  request.view = config.view;
  request.jitter = false;
  std::vector<RgbaImage> phaseFrames;
  for (int k = 0; k < n; ++k)
    phaseFrames.push_back(renderImage(series.phase(k).volume, tf, request).quantized8());

  const auto rmse = [](const RgbaImage& a, const RgbaImage& b) {
    return ImageError::whole(a, b).rmse;
  };
  std::vector<InterpolationRecord> records;
  std::vector<Frames> frames;    // per time: phase k, blend, truth
  std::vector<int> nearerShown;  // per time: the nearer phase
  for (int j = 0; j < n * m; ++j) {
    InterpolationRecord r;
    r.time = double(j) / (n * m);
    r.first = j / m;
    r.weight = double(j % m) / m;
    progress("t = " + std::to_string(r.time));
    const int second = (r.first + 1) % n, nearer = r.weight < 0.5 ? r.first : second;
    const Volume& now = truth.phase(j).volume;
    const Volume& phase = series.phase(r.first).volume;
    r.huPhase = huRmse(phase, now);
    r.huNearer = huRmse(series.phase(nearer).volume, now);
    r.huBlend = huRmse(temporalBlend(phase, series.phase(second).volume, r.weight), now);
    Frames f{phaseFrames[r.first], phaseFrames[r.first],
             renderImage(now, tf, request).quantized8()};
    if (r.weight > 0) {
      RenderRequest atTime = request;
      atTime.cardiacTime = r.time;
      f.blend = renderSeries(series, 0, tf, atTime).image.quantized8();
    }
    r.imagePhase = rmse(f.phase, f.truth);
    r.imageNearer = rmse(phaseFrames[nearer], f.truth);
    r.imageBlend = rmse(f.blend, f.truth);
    records.push_back(r);
    frames.push_back(std::move(f));
    nearerShown.push_back(nearer);
  }
  // Steps from the previous time, the cycle wrapping from the last time to the first.
  const int times = n * m;
  for (int j = 0; j < times; ++j) {
    const int before = (j + times - 1) % times;
    InterpolationRecord& r = records[j];
    r.stepPhase = rmse(frames[j].phase, frames[before].phase);
    r.stepNearer = rmse(phaseFrames[nearerShown[j]], phaseFrames[nearerShown[before]]);
    r.stepBlend = rmse(frames[j].blend, frames[before].blend);
    r.stepTruth = rmse(frames[j].truth, frames[before].truth);
    onRecord(r);
  }
  summarize(records, m, summary);
  if (!config.picture.empty()) {
    const auto worst =
        std::max_element(records.begin(), records.end(),
                         [](const auto& a, const auto& b) { return a.imagePhase < b.imagePhase; });
    summary.pictureTime = worst->time;
    writePicture(frames[worst - records.begin()], config.picture);
    progress("wrote " + config.picture);
  }
  return records;
}

}  // namespace cardio
