#include "bench/StereoBenchmark.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "core/ImageError.h"
#include "core/Median.h"
#include "core/raycast/StereoComposer.h"
#include "core/raycast/VoiStepPolicy.h"
#include "io/PresetLibrary.h"
#include "io/volume/SeriesLoader.h"
#include "render/OffscreenRender.h"

namespace cardio {

namespace {

const std::vector<std::string> kOutputs = {
    "mono", "pair", "anaglyph", "sbs", "sbs-half", "interlaced", "mono+multires", "pair+multires"};
const std::string kMultires = "+multires";

bool multires(const std::string& output) {
  return output.size() > kMultires.size() &&
         output.compare(output.size() - kMultires.size(), kMultires.size(), kMultires) == 0;
}

std::string baseOutput(const std::string& output) {
  return multires(output) ? output.substr(0, output.size() - kMultires.size()) : output;
}

// Rows named OUTPUT+multires add the multires suite's headline setting (paper 3.4: VOI 30 % of
// the volume, n = 3, exact adjustment) to OUTPUT.
RenderRequest requestFor(const StereoSuiteConfig& c, const std::string& row,
                         const VolumeGeometry& geometry) {
  const std::string output = baseOutput(row);
  RenderRequest r;
  r.mapper = c.mapper;
  r.step = c.step;
  r.width = c.width;
  r.height = c.height;
  r.repeats = c.repeats;
  if (multires(row)) {
    const auto [low, high] = VoiStepPolicy::centredBox(geometry, 0.3);
    r.multires = VoiStepPolicy(low, high, 3, MultiresAdjust::Exact);
  }
  if (output == "mono") return r;
  r.stereo = c.stereo;
  return r;
}

// Milliseconds of the best of `repeats` compositions.
double composeMs(const std::string& row, const RenderResult& eyes, int repeats) {
  const std::string output = baseOutput(row);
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
      last[o] = renderTimed(volume, tf, requestFor(c, kOutputs[o], volume.geometry()));
      render[o].push_back(last[o].milliseconds);
      compose[o].push_back(composeMs(kOutputs[o], last[o], c.repeats));
    }
  }
  // The references through the same cameras: mono and the eyes (uniform, for the multires rows
  // too: their error includes what the coarse context costs).
  progress("references (mono and both eyes)");
  auto reference = [&](const std::string& output) {
    RenderRequest r = requestFor(c, output, volume.geometry());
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
    const bool mono = baseOutput(r.output) == "mono";
    const RenderResult& ref = mono ? refMono : refEyes;
    r.rmseLeft = ImageError::footprint(last[o].image, ref.image).rmse;
    r.rmseRight = mono ? r.rmseLeft : ImageError::footprint(last[o].rightEye, ref.rightEye).rmse;
    records.push_back(r);
  }
  // Each row against the mono frame with the same multiresolution setting.
  auto fpsOf = [&](const std::string& output) {
    return std::find_if(records.begin(), records.end(),
                        [&](const StereoRecord& r) { return r.output == output; })
        ->fps();
  };
  const double monoFps = fpsOf("mono"), monoMultiresFps = fpsOf("mono" + kMultires);
  for (StereoRecord& r : records)
    r.ratio = r.fps() / (multires(r.output) ? monoMultiresFps : monoFps);
  return records;
}

}  // namespace cardio
