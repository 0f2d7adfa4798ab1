#include "bench/MultiresBenchmark.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <optional>
#include <stdexcept>

#include <vtkCamera.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include "core/Median.h"
#include "core/ImageError.h"
#include "core/raycast/RayCamera.h"
#include "core/raycast/TransferFunction.h"
#include "io/PresetLibrary.h"
#include "io/export/ImageFile.h"
#include "io/volume/SeriesLoader.h"
#include "io/volume/VtkImageConversion.h"
#include "render/OffscreenRender.h"
#include "render/SharedXDisplay.h"
#include "render/VtkVolumeProperty.h"
#include "render/vtkCardiacRaycastMapper.h"

namespace cardio {

namespace {

// 1 where the pixel's ray meets the VOI box inside the volume (the screen region of the VOI).
std::vector<std::uint8_t> voiRegion(const Volume& volume, const VoiStepPolicy& policy,
                                    const MultiresSuiteConfig& c) {
  const RayCamera rays = rayCamera(makeCamera(volume.geometry(), c.view), c.width, c.height);
  std::vector<std::uint8_t> mask(static_cast<std::size_t>(c.width) * c.height, 0);
  for (int y = 0; y < c.height; ++y)
    for (int x = 0; x < c.width; ++x) {
      const Ray ray = rays.pixelRay(x, y);
      const RayInterval inside = RayCamera::clipToVolume(ray, volume.geometry());
      const RayInterval voi = intersectBox(ray.origin, ray.direction, policy.low(), policy.high());
      mask[static_cast<std::size_t>(y) * c.width + x] =
          std::max(inside.enter, voi.enter) < std::min(inside.exit, voi.exit);
    }
  return mask;
}

// The volume's footprint in the uniform image (alpha above ImageError's threshold) inside
// `voi` (inside true) or outside it.
std::vector<std::uint8_t> footprintPart(const RgbaImage& uniform,
                                        const std::vector<std::uint8_t>& voi, bool inside) {
  std::vector<std::uint8_t> mask(voi.size());
  for (std::size_t i = 0; i < voi.size(); ++i)
    mask[i] = (voi[i] != 0) == inside && uniform.rgba()[4 * i + 3] > 1e-4f;
  return mask;
}

// none, lambda, exact and the uniform image left to right, the VOI region's outline in yellow;
// below the first three their absolute difference to the uniform image, times 4.
void writePicture(const std::vector<RgbaImage>& panels, const std::vector<std::uint8_t>& voi,
                  const std::string& path) {
  const int w = panels[0].width(), h = panels[0].height();
  const RgbaImage& uniform = panels.back();
  RgbaImage out(static_cast<int>(panels.size()) * w, 2 * h);
  out.fill(0, 0, 0, 1);
  auto inside = [&](int x, int y) {
    return x >= 0 && y >= 0 && x < w && y < h && voi[static_cast<std::size_t>(y) * w + x];
  };
  const float yellow[3] = {1.0f, 1.0f, 0.0f};
  for (std::size_t col = 0; col < panels.size(); ++col)
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const float* p = panels[col].pixel(x, y);
        float* upper = out.pixel(static_cast<int>(col) * w + x, h + y);
        const bool edge = inside(x, y) && (!inside(x - 1, y) || !inside(x + 1, y) ||
                                           !inside(x, y - 1) || !inside(x, y + 1));
        std::copy(edge ? yellow : p, (edge ? yellow : p) + 3, upper);
        if (col + 1 == panels.size()) continue;
        float* lower = out.pixel(static_cast<int>(col) * w + x, y);
        for (int ch = 0; ch < 3; ++ch)
          lower[ch] =
              edge ? yellow[ch] : std::min(1.0f, 4.0f * std::abs(p[ch] - uniform.pixel(x, y)[ch]));
      }
  writeImage(out, path);
}

// HWRC's median frame time for each setting (none: uniform), measured in one window with one
// mapper, the settings taking turns frame by frame, so that the machine's load falls on all of
// them alike. Switching only sets uniforms (the two variants are compiled in the warm-up round).
std::vector<double> interleavedHwrcMs(const Volume& volume, const TransferFunction& tf,
                                      const MultiresSuiteConfig& c,
                                      const std::vector<std::optional<VoiStepPolicy>>& settings) {
  vtkNew<vtkRenderWindow> window;
  attachSharedXDisplay(window);
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(c.width, c.height);
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  vtkNew<vtkCardiacRaycastMapper> mapper;
  mapper->SetTransferFunction(tf);
  mapper->SetSampleStep(c.step);
  mapper->SetInputData(toVtkImage(volume));
  vtkNew<vtkVolume> prop;
  prop->SetMapper(mapper);
  prop->SetProperty(makeVolumeProperty(tf));
  renderer->AddVolume(prop);
  renderer->SetActiveCamera(makeCamera(volume.geometry(), c.view));
  std::vector<std::vector<double>> ms(settings.size());
  for (int round = -1; round < c.repeats; ++round)  // round -1: warm-up, not timed
    for (std::size_t i = 0; i < settings.size(); ++i) {
      mapper->SetMultiresolution(settings[i]);
      const auto start = std::chrono::steady_clock::now();
      window->Render();
      window->WaitForCompletion();
      const double elapsed =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
              .count();
      if (round >= 0) ms[i].push_back(elapsed);
    }
  if (!mapper->GetLastError().empty())
    throw std::runtime_error("multires suite: hwrc cannot render: " + mapper->GetLastError());
  std::vector<double> medians;
  for (const auto& m : ms) medians.push_back(median(m));
  return medians;
}

void validate(const MultiresSuiteConfig& c) {
  if (c.fractions.empty() || c.ns.empty())
    throw std::invalid_argument("multires suite: no VOI fractions or no n given");
  if (c.mapper != "hwrc" && c.mapper != "softrc")
    throw std::invalid_argument("multires suite: the mapper must be hwrc or softrc, not " +
                                c.mapper);
  if (c.repeats < 1) throw std::invalid_argument("multires suite: repeats must be at least 1");
}

}  // namespace

std::vector<MultiresRecord> runMultiresSuite(
    const MultiresSuiteConfig& config, const std::function<void(const MultiresRecord&)>& onRecord,
    const std::function<void(const std::string&)>& progress) {
  validate(config);
  const PhaseSeries series = loadSeries(config.input);
  const Volume& volume = series.phase(0).volume;
  const TransferFunction tf = transferFunctionPreset(config.preset);
  RenderRequest request;
  request.mapper = config.mapper;
  request.step = config.step;
  request.width = config.width;
  request.height = config.height;
  request.view = config.view;
  request.mapper = "reference";
  progress("the converged reference (softrc, double, 1/16 voxel)");
  const RgbaImage reference = renderTimed(volume, tf, request).image;
  request.mapper = config.mapper;
  const MultiresAdjust adjusts[3] = {MultiresAdjust::None, MultiresAdjust::Lambda,
                                     MultiresAdjust::Exact};
  std::vector<MultiresRecord> records;
  for (double fraction : config.fractions) {
    const auto [low, high] = VoiStepPolicy::centredBox(volume.geometry(), fraction);
    for (int n : config.ns) {
      progress("VOI " + std::to_string(fraction) + " of the volume, n = " + std::to_string(n));
      request.multires.reset();
      request.repeats = 1;  // images for the errors; hwrc is timed below, interleaved
      const RenderResult uniform = renderTimed(volume, tf, request);
      const VoiStepPolicy box(low, high, n, MultiresAdjust::Exact);
      const auto voi = voiRegion(volume, box, config);
      const auto voiPart = footprintPart(uniform.image, voi, true);
      const auto context = footprintPart(uniform.image, voi, false);
      const double uniformVoiRef = ImageError::masked(reference, uniform.image, voiPart).rmse;
      const bool picture =
          !config.picture.empty() && fraction == config.pictureFraction && n == config.pictureN;
      std::vector<std::optional<VoiStepPolicy>> settings{std::nullopt};
      for (MultiresAdjust adjust : adjusts)
        settings.push_back(VoiStepPolicy(low, high, n, adjust, config.lambda));
      std::vector<RenderResult> images{uniform};
      for (std::size_t i = 1; i < settings.size(); ++i) {
        request.multires = settings[i];
        request.repeats = config.mapper == "hwrc" ? 1 : config.repeats;
        images.push_back(renderTimed(volume, tf, request));
      }
      if (config.mapper == "softrc") {  // a uniform of its own, timed like the others
        request.multires.reset();
        images[0].milliseconds = renderTimed(volume, tf, request).milliseconds;
      }
      std::vector<double> ms;
      if (config.mapper == "hwrc")
        ms = interleavedHwrcMs(volume, tf, config, settings);
      else
        for (const RenderResult& r : images) ms.push_back(r.milliseconds);
      std::vector<RgbaImage> panels;
      for (std::size_t i = 1; i < settings.size(); ++i) {
        const RgbaImage& image = images[i].image;
        MultiresRecord record;
        record.voiFraction = fraction;
        record.n = n;
        record.adjust = multiresAdjustName(settings[i]->adjust());
        record.lambda = settings[i]->adjust() == MultiresAdjust::Lambda ? config.lambda : 0.0;
        record.ms = ms[i];
        record.uniformMs = ms[0];
        const ImageError inVoi = ImageError::masked(uniform.image, image, voiPart);
        const ImageError inContext = ImageError::masked(uniform.image, image, context);
        record.rmseVoi = inVoi.rmse;
        record.rmseContext = inContext.rmse;
        record.rmseVoiReference = ImageError::masked(reference, image, voiPart).rmse;
        record.uniformRmseVoiReference = uniformVoiRef;
        record.voiPixels = inVoi.pixels;
        record.contextPixels = inContext.pixels;
        record.sampleEstimate = 1.0 / (fraction + (1.0 - fraction) / n);
        onRecord(record);
        records.push_back(record);
        if (picture) panels.push_back(image);
      }
      if (picture) {
        panels.push_back(uniform.image);
        writePicture(panels, voi, config.picture);
        progress("wrote " + config.picture);
      }
    }
  }
  return records;
}

}  // namespace cardio
