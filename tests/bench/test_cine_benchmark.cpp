// The 4d suite (paper 3.7, Fig. 13): every row is there, the upload counts show what each way of
// animating 4D costs, and a dynamic HWRC frame of phase k is the image of phase k.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <stdexcept>

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include "core/PhaseSeries.h"
#include "io/volume/SeriesLoader.h"
#include "io/volume/VtkImageConversion.h"
#include "render/CameraSetup.h"
#include "bench/CineBenchmark.h"
#include "render/SharedXDisplay.h"
#include "render/VtkVolumeProperty.h"
#include "render/vtkCardiacRaycastMapper.h"
#include "io/PresetLibrary.h"

namespace cardio {
namespace {

constexpr char kTiny[] = "phantom:size=32,phases=4";

CineSuiteConfig tinyConfig() {
  CineSuiteConfig c;
  c.datasets = {{"tiny", kTiny}};
  c.width = c.height = 64;
  c.frames = 6;
  return c;
}

const CineRecord& row(const std::vector<CineRecord>& rs, const std::string& mapper,
                      const std::string& mode) {
  for (const auto& r : rs)
    if (r.mapper == mapper && r.mode == mode) return r;
  throw std::runtime_error("no row " + mapper + " " + mode);
}

TEST(CineBenchmark, TinySuiteGivesEveryRowWithItsUploadCounts) {
  const auto config = tinyConfig();
  int seen = 0;
  const auto rs = runCineSuite(
      config, [&](const CineRecord&) { ++seen; }, [](const std::string&) {});
  ASSERT_EQ(rs.size(), 13u);
  EXPECT_EQ(seen, 13);
  const auto d = loadSeries(kTiny).geometry().dimensions;
  const std::size_t phaseBytes = 2u * d[0] * d[1] * d[2];
  for (const auto& r : rs) {
    EXPECT_EQ(r.dataset, "tiny");
    EXPECT_EQ(r.phases, 4);
    EXPECT_EQ(r.frames, 6);
    EXPECT_GT(r.fps(), 0.0) << r.mapper << " " << r.mode;
    EXPECT_GE(r.msUpload, 0.0);
    // Every row's last frame is measured against the converged reference of what it shows: at
    // the same step HWRC's pre-integrated segments are nearer to it than VTK's per-sample
    // opacity.
    EXPECT_GT(r.rmseVsReference, 0.0) << r.mapper << " " << r.mode;
    if (r.mapper.rfind("hwrc", 0) == 0) {
      EXPECT_LT(r.rmseVsReference, 0.7 * row(rs, "vtk-swap", r.mode).rmseVsReference)
          << r.mapper << " " << r.mode;
    }
  }
  // Resident: the 4 phase textures are uploaded once; a new phase per frame only rebinds.
  for (const char* mode : {"static", "dynamic"}) {
    const auto& r = row(rs, "hwrc", mode);
    EXPECT_EQ(r.uploads, 0) << mode;
    EXPECT_EQ(r.uploadsTotal, 4) << mode;
    EXPECT_EQ(r.gpuBytes, 4 * phaseBytes);
    EXPECT_NE(r.residency.find("resident"), std::string::npos) << r.residency;
  }
  // A 3-phase ring streams: one phase shown always stays, a new phase per frame uploads.
  const auto& ringStill = row(rs, "hwrc-streaming", "static");
  const auto& ringMoving = row(rs, "hwrc-streaming", "dynamic");
  EXPECT_EQ(ringStill.uploads, 0);
  EXPECT_GE(ringMoving.uploads, config.frames / 2);
  EXPECT_LE(ringMoving.gpuBytes, 3 * phaseBytes);
  EXPECT_NE(ringMoving.residency.find("streaming"), std::string::npos) << ringMoving.residency;
  // Playing forward, the ring is filled ahead: after the first frame's two phases every upload
  // comes from a pixel buffer.
  EXPECT_EQ(ringMoving.uploadsTotal - ringMoving.prefetchedUploads, 2);
  // Without pixel buffers the same ring uploads every phase itself, as many as with them.
  const auto& syncMoving = row(rs, "hwrc-streaming-sync", "dynamic");
  EXPECT_EQ(syncMoving.prefetchedUploads, 0);
  EXPECT_GE(syncMoving.uploads, config.frames / 2);
  EXPECT_NE(syncMoving.residency.find("uploaded as each phase enters it"), std::string::npos)
      << syncMoving.residency;
  // Interpolation blends two resident textures: no uploads either.
  for (const char* mode : {"static", "dynamic"}) {
    EXPECT_EQ(row(rs, "hwrc-interpolated", mode).uploads, 0) << mode;
    EXPECT_EQ(row(rs, "hwrc-interpolated", mode).uploadsTotal, 4) << mode;
  }
  // The per-phase grid skips at least what the union grid skips and draws the same image.
  for (const char* mode : {"static", "dynamic"}) {
    const auto& grid = row(rs, "hwrc-phase-grid", mode);
    EXPECT_EQ(grid.rmseVsUnionGrid, 0.0) << mode;
    EXPECT_GE(grid.emptyBlocks, row(rs, "hwrc", mode).emptyBlocks) << mode;
    EXPECT_GT(row(rs, "hwrc", mode).emptyBlocks, 0.0) << mode;
  }
  // VTK's input swap changes the input on every frame of a dynamic orbit, never in a static one.
  EXPECT_EQ(row(rs, "vtk-swap", "static").uploads, 0);
  EXPECT_EQ(row(rs, "vtk-swap", "dynamic").uploads, config.frames);
  EXPECT_EQ(row(rs, "vtk-visibility", "dynamic").gpuBytes, 4 * phaseBytes);

  const CineSummary s = summarizeCine(rs, "tiny");
  EXPECT_GT(s.dynamicVsStaticHwrc, 0.0);
  EXPECT_GT(s.hwrcVsVtkSwapDynamic, 0.0);
  // The informed VTK idiom (one mapper per phase) stands beside the swap, with each idiom's
  // memory: N phase textures for hwrc and vtk-visibility, one for vtk-swap.
  EXPECT_DOUBLE_EQ(s.hwrcVsVtkVisibilityDynamic,
                   row(rs, "hwrc", "dynamic").fps() / row(rs, "vtk-visibility", "dynamic").fps());
  EXPECT_EQ(s.gpuBytesHwrc, 4 * phaseBytes);
  EXPECT_EQ(s.gpuBytesVtkSwap, phaseBytes);
  EXPECT_EQ(s.gpuBytesVtkVisibility, 4 * phaseBytes);
  // One mapper per phase holds a window-sized 32-bit depth texture and its tables per phase.
  const std::size_t vtkState = 4u * 64 * 64 + 1024 * 16;
  EXPECT_EQ(s.stateBytesVtkSwap, vtkState);
  EXPECT_EQ(s.stateBytesVtkVisibility, 4 * vtkState);
  EXPECT_GT(s.dynamicVsStaticStreaming, 0.0);
  EXPECT_GT(s.interpolatedVsNearestDynamic, 0.0);
  EXPECT_GT(s.prefetchVsSyncStreamingDynamic, 0.0);
  EXPECT_GT(s.phaseGridVsUnionDynamic, 0.0);
}

TEST(CineBenchmark, RefusesBadSettings) {
  auto c = tinyConfig();
  c.frames = 0;
  EXPECT_THROW(runCineSuite(
                   c, [](const CineRecord&) {}, [](const std::string&) {}),
               std::invalid_argument);
  c = tinyConfig();
  c.width = 2;
  EXPECT_THROW(runCineSuite(
                   c, [](const CineRecord&) {}, [](const std::string&) {}),
               std::invalid_argument);
}

// One 96x96 hwrc frame, 8-bit, as the benchmark draws it (no jitter, no temporal blend).
struct Frame {
  vtkNew<vtkRenderWindow> window;
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkCardiacRaycastMapper> mapper;
  vtkNew<vtkVolume> volume;
  static constexpr int kSize = 96;

  Frame(const TransferFunction& tf, const VolumeGeometry& geometry) {
    attachSharedXDisplay(window);
    window->SetOffScreenRendering(1);
    window->SetMultiSamples(0);
    window->SetSize(kSize, kSize);
    window->AddRenderer(renderer);
    mapper->SetTransferFunction(tf);
    mapper->SetSampleStep(0.5);
    mapper->SetJitter(false);
    mapper->SetTemporalInterpolation(false);
    volume->SetMapper(mapper);
    volume->SetProperty(makeVolumeProperty(tf));
    renderer->AddVolume(volume);
    setupCamera(renderer->GetActiveCamera(), geometry, ViewSpec{});
  }
  std::vector<double> draw() {
    window->Render();
    vtkNew<vtkUnsignedCharArray> px;
    window->GetRGBACharPixelData(0, 0, kSize - 1, kSize - 1, 0, px);
    std::vector<double> out(px->GetNumberOfValues());
    for (vtkIdType i = 0; i < px->GetNumberOfValues(); ++i) out[i] = px->GetValue(i);
    return out;
  }
};

double rmse(const std::vector<double>& a, const std::vector<double>& b) {
  double sum = 0;
  for (std::size_t i = 0; i < a.size(); ++i) sum += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(sum / a.size());
}

// Every dynamic frame (a new phase bound per frame) is the static image of its phase, and a
// resident series uploads nothing per frame. Catches a frame that shows a stale or neighbouring
// phase (neighbouring phases differ by 3-6/255 RMSE here) and a per-frame re-upload.
TEST(CineBenchmark, DynamicFrameOfPhaseKIsTheImageOfPhaseK) {
  auto series = std::make_shared<const PhaseSeries>(loadSeries("phantom:size=48,phases=4"));
  const auto tf = transferFunctionPreset("cardiac");
  Frame cine(tf, series->geometry());
  cine.mapper->SetPhaseSeries(series);
  const std::vector<int> order{0, 1, 2, 3, 2, 0};
  std::vector<std::vector<double>> shown;
  std::vector<int> uploads;
  for (int k : order) {
    cine.mapper->SetPhase(k);
    shown.push_back(cine.draw());
    uploads.push_back(cine.mapper->GetVolumeUploadCount());
  }
  ASSERT_TRUE(cine.mapper->GetLastError().empty()) << cine.mapper->GetLastError();
  EXPECT_NE(cine.mapper->GetPhaseResidency().find("all 4 phases resident"), std::string::npos)
      << cine.mapper->GetPhaseResidency();
  // All four phases go up in the first frame; no frame after it uploads anything.
  for (std::size_t f = 0; f < order.size(); ++f) EXPECT_EQ(uploads[f], 4) << "frame " << f;
  std::vector<std::vector<double>> still;
  for (int k = 0; k < 4; ++k) {
    Frame single(tf, series->geometry());
    single.mapper->SetInputData(toVtkImage(series->phase(k).volume));
    still.push_back(single.draw());
  }
  for (std::size_t f = 0; f < order.size(); ++f) {
    const double same = rmse(shown[f], still[order[f]]);
    const double neighbour = rmse(shown[f], still[(order[f] + 1) % 4]);
    std::cout << "frame " << f << " (phase " << order[f] << "): rmse " << same << " to its phase, "
              << neighbour << " to the next (0..255)\n";
    EXPECT_EQ(same, 0.0) << "frame " << f;  // same voxels, same program: the same pixels
    // The phases differ, so the comparison above could fail.
    EXPECT_GT(neighbour, 0.5) << "frame " << f;
  }
}

}  // namespace
}  // namespace cardio
