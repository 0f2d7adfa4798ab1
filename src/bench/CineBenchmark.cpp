#include "bench/CineBenchmark.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <stdexcept>

#include <vtkCamera.h>
#include <vtkGPUVolumeRayCastMapper.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include "core/ImageError.h"
#include "core/Median.h"
#include "core/PhaseSeries.h"
#include "core/TemporalBlend.h"
#include "io/volume/SeriesLoader.h"
#include "io/volume/VtkImageConversion.h"
#include "render/CameraSetup.h"
#include "render/OffscreenRender.h"
#include "render/RaycastTransferTables.h"
#include "render/SharedXDisplay.h"
#include "render/VtkVolumeProperty.h"
#include "render/vtkCardiacRaycastMapper.h"
#include "io/PresetLibrary.h"

namespace cardio {

CineSuiteConfig CineSuiteConfig::standard(bool large) {
  CineSuiteConfig c;
  c.datasets = {{"phantom10", "phantom:phases=10"}, {"phantom20", "phantom:phases=20"}};
  if (!large) return c;
  c.datasets.push_back({"phantom512", "phantom:dims=512x512x256,phases=10"});
  c.datasets.push_back({"phantom512x20", "phantom:dims=512x512x256,phases=20"});
  return c;
}

namespace {

using Clock = std::chrono::steady_clock;

// What one run needs to know of its data set.
struct CineData {
  std::string name;
  std::shared_ptr<const PhaseSeries> series;
  std::vector<vtkSmartPointer<vtkImageData>> images;  // one per phase, for VTK's mapper
  TransferFunction tf;
  std::size_t phaseBytes = 0;
  int phases() const { return static_cast<int>(series->size()); }
};

// One off-screen window per run, so no run inherits another's GPU state.
struct CineWindow {
  vtkNew<vtkRenderWindow> window;
  vtkNew<vtkRenderer> renderer;

  explicit CineWindow(const CineSuiteConfig& config) {
    attachSharedXDisplay(window);
    window->SetOffScreenRendering(1);
    window->SetMultiSamples(0);
    window->SetSize(config.width, config.height);
    renderer->SetBackground(0, 0, 0);
    window->AddRenderer(renderer);
  }
};

// Renders the warm-up frames, then the timed orbit; `showFrame(f, timed)` picks what frame f
// (counted from the first warm-up frame) shows. Returns the median ms of the timed frames.
double timeOrbit(CineWindow& w, const CineSuiteConfig& config, const VolumeGeometry& geometry,
                 const std::function<void(int, bool)>& showFrame) {
  std::vector<double> ms;
  for (int f = 0; f < config.warmup + config.frames; ++f) {
    const bool timed = f >= config.warmup;
    const auto start = Clock::now();
    showFrame(f, timed);
    ViewSpec view;
    view.azimuth = 30.0 + 360.0 * (f - config.warmup) / config.frames;
    setupCamera(w.renderer->GetActiveCamera(), geometry, view);
    w.window->Render();
    w.window->WaitForCompletion();
    if (timed)
      ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
  }
  return median(ms);
}

std::vector<unsigned char> pixels(CineWindow& w, const CineSuiteConfig& config) {
  vtkNew<vtkUnsignedCharArray> rgb;
  w.window->GetPixelData(0, 0, config.width - 1, config.height - 1, 0, rgb);
  const auto* p = rgb->GetPointer(0);
  return {p, p + rgb->GetNumberOfValues()};
}

double rmse(const std::vector<unsigned char>& a, const std::vector<unsigned char>& b) {
  if (a.empty() || a.size() != b.size()) return -1;
  double sum = 0;
  for (std::size_t i = 0; i < a.size(); ++i) sum += (double(a[i]) - b[i]) * (double(a[i]) - b[i]);
  return std::sqrt(sum / a.size());
}

std::size_t depthTextureBytes(const CineSuiteConfig& config) {
  return 4u * static_cast<std::size_t>(config.width) * config.height;
}

std::size_t hwrcStateBytes(const CineData& data, const CineSuiteConfig& config) {
  const std::size_t pre = RaycastTransferTables::kPreIntegrationSize;
  const auto& d = data.series->geometry().dimensions;
  std::size_t blocks = 1;
  for (int a = 0; a < 3; ++a) blocks *= (d[a] + 7) / 8;
  return 16 * (pre * pre + RaycastTransferTables::kClassificationSize) + depthTextureBytes(config) +
         blocks;
}

std::size_t vtkMapperStateBytes(const CineSuiteConfig& config) {
  return depthTextureBytes(config) + 1024 * (12 + 4);
}

CineRecord baseRecord(const CineData& data, const CineSuiteConfig& config, const char* mapper,
                      bool dynamic) {
  CineRecord r;
  r.dataset = data.name;
  r.mapper = mapper;
  r.mode = dynamic ? "dynamic" : "static";
  r.phases = data.phases();
  r.width = config.width;
  r.height = config.height;
  r.frames = config.frames;
  return r;
}

// How one HWRC row is configured.
struct HwrcVariant {
  const char* name;
  std::size_t budget = 0;  // 0: every phase resident (ask the GPU)
  bool interpolated = false;
  bool perPhaseGrid = false;
  int prefetch = vtkCardiacRaycastMapper::PREFETCH_ALWAYS;  // streaming rows: measured as named
};

CineRecord runHwrc(const CineData& data, const CineSuiteConfig& config, const HwrcVariant& variant,
                   bool dynamic) {
  CineWindow w(config);
  vtkNew<vtkCardiacRaycastMapper> mapper;
  mapper->SetTransferFunction(data.tf);
  mapper->SetSampleStep(config.step);
  mapper->SetJitter(false);  // as VTK's mapper below (UseJittering off)
  mapper->SetTemporalInterpolation(variant.interpolated);
  mapper->SetPhaseMemoryBudget(variant.budget);
  mapper->SetPerPhaseSkipGrid(variant.perPhaseGrid);
  mapper->SetStreamingPrefetch(variant.prefetch);
  mapper->SetPhaseSeries(data.series);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(makeVolumeProperty(data.tf));
  w.renderer->AddVolume(volume);
  int uploadsBefore = 0;
  bool counting = false;
  double emptySum = 0;
  CineRecord r = baseRecord(data, config, variant.name, dynamic);
  r.ms = timeOrbit(w, config, data.series->geometry(), [&](int f, bool timed) {
    if (timed && !counting) {
      uploadsBefore = mapper->GetVolumeUploadCount();
      counting = true;
    }
    // The grid of the timed frame before this one (this frame's is made inside Render()).
    if (timed && f > config.warmup) emptySum += mapper->GetEmptyBlockFraction();
    const int k = dynamic ? f % data.phases() : 0;
    if (variant.interpolated)
      mapper->SetCardiacTime((k + 0.5) / data.phases());
    else
      mapper->SetPhase(k);
  });
  if (!mapper->GetLastError().empty())
    throw std::runtime_error("bench 4d: hwrc cannot render on this GL: " + mapper->GetLastError());
  r.uploadsTotal = mapper->GetVolumeUploadCount();
  r.uploads = r.uploadsTotal - uploadsBefore;
  r.gpuBytes = mapper->GetPhaseTextureBytes();
  r.residency = mapper->GetPhaseResidency();
  r.prefetchedUploads = mapper->GetPrefetchedUploadCount();
  r.emptyBlocks = (emptySum + mapper->GetEmptyBlockFraction()) / config.frames;
  r.stateBytes = hwrcStateBytes(data, config);
  r.lastFrame = pixels(w, config);
  return r;
}

void configureVtkMapper(vtkGPUVolumeRayCastMapper* mapper, const CineData& data,
                        const CineSuiteConfig& config) {
  const Vec3& s = data.series->geometry().spacing;
  mapper->SetAutoAdjustSampleDistances(0);
  mapper->SetLockSampleDistanceToInputSpacing(0);
  mapper->SetSampleDistance(config.step * std::min({s[0], s[1], s[2]}));
  mapper->SetUseJittering(0);
  mapper->SetBlendModeToComposite();
}

// How VTK users animate 4D: one mapper whose input is swapped to the phase shown.
CineRecord runVtkSwap(const CineData& data, const CineSuiteConfig& config, bool dynamic) {
  CineWindow w(config);
  vtkNew<vtkGPUVolumeRayCastMapper> mapper;
  configureVtkMapper(mapper, data, config);
  mapper->SetInputData(data.images[0]);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(makeVolumeProperty(data.tf));
  w.renderer->AddVolume(volume);
  CineRecord r = baseRecord(data, config, "vtk-swap", dynamic);
  r.ms = timeOrbit(w, config, data.series->geometry(), [&](int f, bool timed) {
    vtkImageData* image = data.images[dynamic ? f % data.phases() : 0];
    if (mapper->GetInput() == image) return;
    mapper->SetInputData(image);
    if (timed) ++r.uploads;
  });
  r.uploadsTotal = r.uploads;
  r.gpuBytes = data.phaseBytes;
  r.stateBytes = vtkMapperStateBytes(config);
  r.lastFrame = pixels(w, config);
  return r;
}

// The other VTK way: a mapper and volume per phase, only the phase shown visible. Every phase is
// drawn once before the orbit so that all of them are on the GPU when it is timed.
CineRecord runVtkVisibility(const CineData& data, const CineSuiteConfig& config) {
  CineWindow w(config);
  std::vector<vtkSmartPointer<vtkVolume>> volumes;
  for (const auto& image : data.images) {
    vtkNew<vtkGPUVolumeRayCastMapper> mapper;
    configureVtkMapper(mapper, data, config);
    mapper->SetInputData(image);
    auto volume = vtkSmartPointer<vtkVolume>::New();
    volume->SetMapper(mapper);
    volume->SetProperty(makeVolumeProperty(data.tf));
    w.renderer->AddVolume(volume);
    volumes.push_back(volume);
  }
  auto show = [&](int k) {
    for (int i = 0; i < data.phases(); ++i) volumes[i]->SetVisibility(i == k);
  };
  setupCamera(w.renderer->GetActiveCamera(), data.series->geometry(), ViewSpec{});
  for (int k = 0; k < data.phases(); ++k) {
    show(k);
    w.window->Render();
  }
  CineRecord r = baseRecord(data, config, "vtk-visibility", true);
  r.ms =
      timeOrbit(w, config, data.series->geometry(), [&](int f, bool) { show(f % data.phases()); });
  r.uploadsTotal = data.phases();
  r.gpuBytes = data.phaseBytes * data.phases();
  r.stateBytes = vtkMapperStateBytes(config) * data.phases();
  r.lastFrame = pixels(w, config);
  return r;
}

CineData loadCineData(const BenchmarkDataset& dataset, const std::string& preset) {
  CineData data;
  data.name = dataset.name;
  data.tf = transferFunctionPreset(preset);
  data.series = std::make_shared<const PhaseSeries>(loadSeries(dataset.input, dataset.nan));
  if (data.series->empty())
    throw std::invalid_argument("bench 4d: " + dataset.input + " has no phases");
  for (std::size_t k = 0; k < data.series->size(); ++k)
    data.images.push_back(toVtkImage(data.series->phase(k).volume));
  const auto& d = data.series->geometry().dimensions;
  data.phaseBytes = sizeof(int16_t) * d[0] * d[1] * static_cast<std::size_t>(d[2]);
  return data;
}

// The converged reference (OffscreenRender's "reference": SOFTRC in double at 1/16 voxel) of what
// a row's last timed frame shows, rendered once per volume shown and kept for the other rows.
class CineReferences {
 public:
  CineReferences(const CineData& data, const CineSuiteConfig& config)
      : data_(data), config_(config) {
    request_.mapper = "reference";
    request_.width = config.width;
    request_.height = config.height;
    request_.view.azimuth = 30.0 + 360.0 * (config.frames - 1) / config.frames;
  }

  // RMSE (0..255) over the footprint of the row's last frame against the reference.
  double rmse(const CineRecord& r) {
    const int n = data_.phases();
    const int k = r.mode == "dynamic" ? (config_.warmup + config_.frames - 1) % n : 0;
    const bool blend = r.mapper == "hwrc-interpolated";
    const std::string key = (blend ? "blend " : "phase ") + std::to_string(k);
    auto found = images_.find(key);
    if (found == images_.end()) {
      const Volume& a = data_.series->phase(k).volume;
      const Volume shown =
          blend ? temporalBlend(a, data_.series->phase((k + 1) % n).volume, 0.5) : a;
      found = images_.emplace(key, renderImage(shown, data_.tf, request_).quantized8()).first;
    }
    RgbaImage frame(config_.width, config_.height);
    for (std::size_t p = 0; p < frame.pixelCount(); ++p) {
      const unsigned char* rgb = &r.lastFrame[3 * p];
      float* out = &frame.rgba()[4 * p];
      for (int c = 0; c < 3; ++c) out[c] = rgb[c] / 255.0f;
      out[3] = rgb[0] || rgb[1] || rgb[2] ? 1.0f : 0.0f;  // in the footprint where it drew
    }
    return ImageError::footprint(frame, found->second).rmse;
  }

 private:
  const CineData& data_;
  const CineSuiteConfig& config_;
  RenderRequest request_;
  std::map<std::string, RgbaImage> images_;
};

void validate(const CineSuiteConfig& c) {
  if (c.width < 8 || c.height < 8 || c.width > 8192 || c.height > 8192)
    throw std::invalid_argument("bench 4d: bad window size " + std::to_string(c.width) + "x" +
                                std::to_string(c.height));
  if (c.frames < 1 || c.warmup < 0)
    throw std::invalid_argument("bench 4d: frames must be >= 1 and warm-up frames >= 0");
  if (!(c.step > 0)) throw std::invalid_argument("bench 4d: step must be positive");
}

}  // namespace

std::vector<CineRecord> runCineSuite(const CineSuiteConfig& config,
                                     const std::function<void(const CineRecord&)>& onRecord,
                                     const std::function<void(const std::string&)>& progress) {
  validate(config);
  const bool gridWithoutHwrc =
      std::find(config.rows.begin(), config.rows.end(), "hwrc-phase-grid") != config.rows.end() &&
      std::find(config.rows.begin(), config.rows.end(), "hwrc") == config.rows.end();
  if (gridWithoutHwrc)
    throw std::invalid_argument("bench 4d: the hwrc-phase-grid row is checked against hwrc's");
  std::vector<CineRecord> records;
  for (const auto& dataset : config.datasets) {
    progress("loading " + dataset.name + " (" + dataset.input + ")");
    const CineData data = loadCineData(dataset, config.preset);
    CineReferences references(data, config);
    auto keep = [&](CineRecord r) {
      progress(data.name + ": " + r.mapper + " " + r.mode + " against the reference");
      r.rmseVsReference = references.rmse(r);
      onRecord(r);
      records.push_back(std::move(r));
    };
    // Dynamic rows carry their upload cost: the same mapper's dynamic ms minus its static ms.
    auto wanted = [&](const std::string& row) {
      return config.rows.empty() ||
             std::find(config.rows.begin(), config.rows.end(), row) != config.rows.end();
    };
    auto pair = [&](const std::function<CineRecord(bool)>& run, const std::string& what) {
      if (!wanted(what)) return 0.0;
      progress(data.name + ": " + what + " static");
      CineRecord still = run(false);
      keep(still);
      progress(data.name + ": " + what + " dynamic");
      CineRecord moving = run(true);
      moving.msUpload = std::max(0.0, moving.ms - still.ms);
      keep(moving);
      return still.ms;
    };
    const std::size_t hwrcDynamic = records.size() + 1;
    pair([&](bool dyn) { return runHwrc(data, config, {"hwrc"}, dyn); }, "hwrc");
    // A ring of 3 phases forces streaming (one upload per new phase).
    pair(
        [&](bool dyn) {
          return runHwrc(data, config, {"hwrc-streaming", 3 * data.phaseBytes}, dyn);
        },
        "hwrc-streaming");
    // The same ring without pixel buffers: each phase uploaded in the frame it enters the ring.
    pair(
        [&](bool dyn) {
          return runHwrc(data, config,
                         {"hwrc-streaming-sync", 3 * data.phaseBytes, false, false,
                          vtkCardiacRaycastMapper::PREFETCH_NEVER},
                         dyn);
        },
        "hwrc-streaming-sync");
    pair(
        [&](bool dyn) {
          return runHwrc(data, config, {"hwrc-interpolated", 0, true}, dyn);
        },
        "hwrc-interpolated");
    pair(
        [&](bool dyn) {
          CineRecord r = runHwrc(data, config, {"hwrc-phase-grid", 0, false, true}, dyn);
          // The same orbit as hwrc's: its last frame must be hwrc's last frame.
          r.rmseVsUnionGrid = rmse(r.lastFrame, records[hwrcDynamic - (dyn ? 0 : 1)].lastFrame);
          return r;
        },
        "hwrc-phase-grid");
    const double swapStaticMs =
        pair([&](bool dyn) { return runVtkSwap(data, config, dyn); }, "vtk-swap");
    if (!wanted("vtk-visibility")) continue;
    progress(data.name + ": vtk-visibility dynamic");
    CineRecord visible = runVtkVisibility(data, config);
    visible.msUpload = swapStaticMs > 0 ? std::max(0.0, visible.ms - swapStaticMs) : 0.0;
    keep(visible);
  }
  return records;
}

CineSummary summarizeCine(const std::vector<CineRecord>& records, const std::string& dataset) {
  auto fps = [&](const std::string& mapper, const std::string& mode) {
    for (const auto& r : records)
      if (r.dataset == dataset && r.mapper == mapper && r.mode == mode) return r.fps();
    return 0.0;
  };
  auto ratio = [](double a, double b) { return b > 0 ? a / b : 0.0; };
  CineSummary s;
  s.dataset = dataset;
  s.dynamicVsStaticHwrc = ratio(fps("hwrc", "dynamic"), fps("hwrc", "static"));
  s.hwrcVsVtkSwapDynamic = ratio(fps("hwrc", "dynamic"), fps("vtk-swap", "dynamic"));
  s.hwrcVsVtkVisibilityDynamic = ratio(fps("hwrc", "dynamic"), fps("vtk-visibility", "dynamic"));
  for (const auto& r : records) {
    if (r.dataset != dataset || r.mode != "dynamic") continue;
    if (r.mapper == "hwrc") {
      s.gpuBytesHwrc = r.gpuBytes;
      s.stateBytesHwrc = r.stateBytes;
    } else if (r.mapper == "vtk-swap") {
      s.gpuBytesVtkSwap = r.gpuBytes;
      s.stateBytesVtkSwap = r.stateBytes;
    } else if (r.mapper == "vtk-visibility") {
      s.gpuBytesVtkVisibility = r.gpuBytes;
      s.stateBytesVtkVisibility = r.stateBytes;
    }
  }
  s.dynamicVsStaticStreaming =
      ratio(fps("hwrc-streaming", "dynamic"), fps("hwrc-streaming", "static"));
  s.prefetchVsSyncStreamingDynamic =
      ratio(fps("hwrc-streaming", "dynamic"), fps("hwrc-streaming-sync", "dynamic"));
  s.interpolatedVsNearestDynamic =
      ratio(fps("hwrc-interpolated", "dynamic"), fps("hwrc", "dynamic"));
  s.phaseGridVsUnionDynamic = ratio(fps("hwrc-phase-grid", "dynamic"), fps("hwrc", "dynamic"));
  return s;
}

}  // namespace cardio
