#include "bench/StereoBenchmark.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "core/ImageError.h"
#include "core/StereoComposer.h"
#include "io/PresetLibrary.h"
#include "io/SeriesLoader.h"
#include "render/OffscreenRender.h"

namespace cardio {

namespace {

const std::vector<std::string> kOutputs = {"mono", "pair",     "anaglyph",
                                           "sbs",  "sbs-half", "interlaced"};

double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

RenderRequest requestFor(const StereoSuiteConfig& c, const std::string& output) {
  RenderRequest r;
  r.mapper = c.mapper;
  r.step = c.step;
  r.width = c.width;
  r.height = c.height;
  r.repeats = c.repeats;
  if (output == "mono") return r;
  r.stereo = c.stereo;
  return r;
}

// Milliseconds of the best of `repeats` compositions.
double composeMs(const std::string& output, const RenderResult& eyes, int repeats) {
  if (output == "mono" || output == "pair") return 0.0;
  const StereoOutput o = StereoComposer::parse(output);
  std::vector<double> ms;
  for (int i = 0; i < repeats; ++i) {
    const auto start = std::chrono::steady_clock::now();
    const RgbaImage composed = StereoComposer::compose(o, eyes.image, eyes.rightEye);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                     .count());
    if (composed.empty()) throw std::logic_error("stereo: nothing composed");
  }
  return median(ms);
}

}  // namespace

std::vector<StereoRecord> runStereoSuite(const StereoSuiteConfig& c,
                                         const std::function<void(const std::string&)>& progress) {
  if (c.width < 8 || c.height < 8 || c.rounds < 1 || c.repeats < 1)
    throw std::invalid_argument("stereo suite: size must be at least 8x8, rounds and repeats >= 1");
  StereoComposer::checkWidth(StereoOutput::SideBySideHalf, c.width);
  const PhaseSeries series = loadSeries(c.input);
  const Volume& volume = series.phase(0).volume;
  const TransferFunction tf = transferFunctionPreset(c.preset);

  std::vector<std::vector<double>> render(kOutputs.size()), compose(kOutputs.size());
  std::vector<RenderResult> last(kOutputs.size());
  for (int round = 0; round < c.rounds; ++round) {
    progress("round " + std::to_string(round + 1) + " of " + std::to_string(c.rounds));
    for (std::size_t o = 0; o < kOutputs.size(); ++o) {
      last[o] = renderTimed(volume, tf, requestFor(c, kOutputs[o]));
      render[o].push_back(last[o].milliseconds);
      compose[o].push_back(composeMs(kOutputs[o], last[o], c.repeats));
    }
  }
  // The references through the same cameras: mono and the eyes.
  progress("references (mono and both eyes)");
  auto reference = [&](const std::string& output) {
    RenderRequest r = requestFor(c, output);
    r.mapper = "reference";
    r.repeats = 1;
    return renderTimed(volume, tf, r);
  };
  const RenderResult refMono = reference("mono"), refEyes = reference("pair");

  std::vector<StereoRecord> records;
  for (std::size_t o = 0; o < kOutputs.size(); ++o) {
    StereoRecord r;
    r.output = kOutputs[o];
    r.msRender = median(render[o]);
    r.msCompose = median(compose[o]);
    r.uploads = last[o].volumeUploads;
    const RenderResult& ref = r.output == "mono" ? refMono : refEyes;
    r.rmseLeft = ImageError::footprint(last[o].image, ref.image).rmse;
    r.rmseRight = r.output == "mono" ? r.rmseLeft
                                     : ImageError::footprint(last[o].rightEye, ref.rightEye).rmse;
    records.push_back(r);
  }
  for (StereoRecord& r : records) r.ratio = r.fps() / records.front().fps();
  return records;
}

}  // namespace cardio
