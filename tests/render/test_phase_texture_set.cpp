// 4D rendering through dynamic texture binding (paper 3.7): every phase of a series resident as
// its own texture, the phase (or two phases blended in time) a frame shows bound per frame. The
// series path must draw exactly what the same volume gives through SetInputData, and the
// blend mix(hu_k, hu_k+1, w) what the blended volume gives; all within 0.5/255 RMSE on a float
// (RGBA32F) target.
#include <gtest/gtest.h>

#include <vtkCamera.h>
#include <vtkFramebufferPass.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkRenderStepsPass.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkTextureObject.h>
#include <vtkVolume.h>
#include <vtk_glew.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <random>
#include <stdexcept>

#include "core/ImageError.h"
#include "core/PhaseSeries.h"
#include "core/raycast/RgbaImage.h"
#include "core/TemporalBlend.h"
#include "core/raycast/TransferFunction.h"
#include "core/Volume.h"
#include "io/volume/VtkImageConversion.h"
#include "render/CameraSetup.h"
#include "render/FloatTarget.h"
#include "render/PhasePrefetcher.h"
#include "render/PhaseTextureSet.h"
#include "render/SharedXDisplay.h"
#include "render/vtkCardiacRaycastMapper.h"
#include "io/PresetLibrary.h"

namespace cardio {
namespace {

constexpr int kSize = 32;
constexpr int kPixels = 96;

VolumeGeometry cube(int n = kSize) {
  VolumeGeometry g;
  g.dimensions = {n, n, n};
  g.spacing = {1.0, 1.0, 1.2};
  g.origin = {-10.0, 5.0, 20.0};
  return g;
}

// Phase k of a beating phantom: fat in air, a contrast sphere that moves (along the
// diagonal) and swells with k, and a fixed bone rod
// beside it.
Volume beatingPhase(int k) {
  Volume v(cube());
  std::mt19937 rng(11 + k);
  std::normal_distribution<double> noise(0.0, 15.0);
  const double c = -0.12 + 0.08 * k, r2 = 0.015 + 0.006 * k;
  for (int z = 0; z < kSize; ++z)
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x) {
        const double px = (x + 0.5) / kSize - 0.5, py = (y + 0.5) / kSize - 0.5,
                     pz = (z + 0.5) / kSize - 0.5;
        double hu = -1000.0;
        if (px * px + py * py < 0.2) hu = -100.0 + noise(rng);
        if ((px - c) * (px - c) + (py - c) * (py - c) + (pz + c) * (pz + c) < r2)
          hu = 400.0 + noise(rng);
        if (std::abs(px + 0.3) < 0.04 && std::abs(py) < 0.04) hu = 1200.0;
        v.at(x, y, z) = static_cast<int16_t>(std::clamp(hu, -1024.0, 3071.0));
      }
  return v;
}

Volume constant(int16_t hu) { return Volume(cube(), hu); }

PhaseSeries beatingSeries(int phases) {
  PhaseSeries series;
  for (int k = 0; k < phases; ++k) series.add(beatingPhase(k), 100.0 * k / phases);
  return series;
}

// What the shader's blend gives, rounded to int16: the volume to compare a blended frame with.
Volume blended(const Volume& a, const Volume& b, double w) { return temporalBlend(a, b, w); }

double rmse255(const RgbaImage& a, const RgbaImage& b) { return ImageError::whole(a, b).rmse; }

void report(const std::string& what, double value) {
  std::cout << "[ phases ] " << ::testing::UnitTest::GetInstance()->current_test_info()->name()
            << ": " << what << " " << value << "\n";
}

// One offscreen window drawing HWRC into an RGBA32F target (as test_hwrc's HwrcScene).
class Scene {
 public:
  explicit Scene(int blendMode = vtkVolumeMapper::COMPOSITE_BLEND) {
    mapper_->SetTransferFunction(transferFunctionPreset("cardiac"));
    mapper_->SetJitter(false);
    mapper_->SetBlendMode(blendMode);
    prop_->SetMapper(mapper_);
    renderer_->SetBackground(0.2, 0.4, 0.6);
    renderer_->AddVolume(prop_);
    attachSharedXDisplay(window_);
    window_->SetOffScreenRendering(1);
    window_->SetMultiSamples(0);
    window_->SetAlphaBitPlanes(1);
    window_->SetSize(kPixels, kPixels);
    window_->AddRenderer(renderer_);
    ViewSpec view;
    setupCamera(renderer_->GetActiveCamera(), cube(), view);
    renderer_->GetActiveCamera()->Azimuth(25);
    renderer_->GetActiveCamera()->Elevation(15);
    target_->SetDelegatePass(steps_);
    target_->SetColorFormat(vtkTextureObject::Float32);
    target_->SetDepthFormat(vtkTextureObject::Float32);
    renderer_->SetPass(target_);
  }

  vtkCardiacRaycastMapper* mapper() { return mapper_; }

  void setInput(const Volume& volume) {
    image_ = toVtkImage(volume);
    mapper_->SetInputData(image_);
  }

  RgbaImage render() {
    window_->Render();
    EXPECT_EQ(mapper_->GetLastError(), "");
    return downloadColor(window_, target_, kPixels, kPixels);
  }

 private:
  vtkNew<vtkRenderStepsPass> steps_;
  vtkNew<vtkFramebufferPass> target_;
  vtkSmartPointer<vtkImageData> image_;
  vtkNew<vtkCardiacRaycastMapper> mapper_;
  vtkNew<vtkVolume> prop_;
  vtkNew<vtkRenderer> renderer_;
  vtkNew<vtkRenderWindow> window_;
};

RgbaImage renderAlone(const Volume& volume, int blendMode = vtkVolumeMapper::COMPOSITE_BLEND) {
  Scene scene(blendMode);
  scene.setInput(volume);
  return scene.render();
}

TEST(PhaseTextureSet, SeriesPhaseMatchesThatPhaseLoadedAlone) {
  const PhaseSeries series = beatingSeries(4);
  Scene scene;
  scene.mapper()->SetPhaseSeries(series);
  scene.mapper()->SetPhase(2);
  const RgbaImage viaSeries = scene.render();
  const double rmse = rmse255(viaSeries, renderAlone(series.phase(2).volume));
  report("RMSE vs phase 2 alone (/255)", rmse);
  EXPECT_LE(rmse, 0.5);
  // The phases differ enough that binding a neighbour would be caught.
  const double neighbour = rmse255(viaSeries, renderAlone(series.phase(1).volume));
  report("RMSE vs phase 1 alone (/255)", neighbour);
  EXPECT_GT(neighbour, 2.0);
}

TEST(PhaseTextureSet, CardiacTimeAtAPhasePositionRendersExactlyThatPhase) {
  const PhaseSeries series = beatingSeries(4);
  Scene scene;
  scene.mapper()->SetPhaseSeries(series);
  scene.mapper()->SetPhase(3);
  const RgbaImage exact = scene.render();
  scene.mapper()->SetCardiacTime(series.phase(3).rrPercent / 100.0);
  EXPECT_EQ(scene.mapper()->GetFirstPhase(), 3);
  EXPECT_EQ(scene.mapper()->GetPhaseWeight(), 0.0);
  const double rmse = rmse255(scene.render(), exact);
  report("RMSE cardiac time 0.75 vs SetPhase(3) (/255)", rmse);
  EXPECT_EQ(rmse, 0.0);
}

TEST(PhaseTextureSet, HalfwayBetweenConstantPhasesShowsTheMeanHu) {
  // MIP of constant volumes: every pixel is the transfer function at the blended HU.
  PhaseSeries series;
  series.add(constant(100), 0.0);
  series.add(constant(600), 50.0);
  Scene scene(vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND);
  scene.mapper()->SetPhaseSeries(series);
  scene.mapper()->SetCardiacTime(0.25);
  EXPECT_EQ(scene.mapper()->GetFirstPhase(), 0);
  EXPECT_EQ(scene.mapper()->GetSecondPhase(), 1);
  EXPECT_DOUBLE_EQ(scene.mapper()->GetPhaseWeight(), 0.5);
  const RgbaImage half = scene.render();
  const int blend = vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND;
  const double rmse = rmse255(half, renderAlone(constant(350), blend));
  report("RMSE vs constant 350 HU alone (/255)", rmse);
  EXPECT_LE(rmse, 0.5);
  EXPECT_GT(rmse255(half, renderAlone(constant(100), blend)), 2.0);
  EXPECT_GT(rmse255(half, renderAlone(constant(600), blend)), 2.0);
}

TEST(PhaseTextureSet, BlendedFrameMatchesTheBlendedVolumeWithSkipping) {
  // The sphere moves between the phases: an empty-space grid of one phase only would cut the
  // other phase's sphere out of the blend; the union grid must not.
  const PhaseSeries series = beatingSeries(4);
  Scene scene;
  scene.mapper()->SetPhaseSeries(series);
  scene.mapper()->SetCardiacTime(0.25 + 0.25 * 0.4);  // phases 1 and 2, w = 0.4
  EXPECT_NEAR(scene.mapper()->GetPhaseWeight(), 0.4, 1e-12);
  const RgbaImage frame = scene.render();
  const Volume expected = blended(series.phase(1).volume, series.phase(2).volume, 0.4);
  const double rmse = rmse255(frame, renderAlone(expected));
  report("RMSE vs CPU-blended volume alone (/255)", rmse);
  EXPECT_LE(rmse, 0.5);
  scene.mapper()->TemporalInterpolationOff();
  EXPECT_EQ(scene.mapper()->GetPhaseWeight(), 0.0);
  EXPECT_LE(rmse255(scene.render(), renderAlone(series.phase(1).volume)), 0.5);
}

TEST(PhaseTextureSet, PerPhaseGridSkipsMoreAndDrawsTheUnionGridsImage) {
  // The sphere moves across blocks: the union grid keeps every block it ever fills, a frame's own
  // grid only those it fills then; neither may change a pixel.
  const auto series = std::make_shared<const PhaseSeries>(beatingSeries(4));
  Scene unionGrid, phaseGrid;
  unionGrid.mapper()->SetPhaseSeries(series);
  phaseGrid.mapper()->SetPhaseSeries(series);
  phaseGrid.mapper()->SetPerPhaseSkipGrid(true);
  for (const double t : {0.0, 0.25 + 0.25 * 0.4, 0.75}) {
    unionGrid.mapper()->SetCardiacTime(t);
    phaseGrid.mapper()->SetCardiacTime(t);
    const double rmse = rmse255(phaseGrid.render(), unionGrid.render());
    const double unionEmpty = unionGrid.mapper()->GetEmptyBlockFraction();
    const double phaseEmpty = phaseGrid.mapper()->GetEmptyBlockFraction();
    report("t " + std::to_string(t) + ": empty blocks union " + std::to_string(unionEmpty) +
               ", per phase " + std::to_string(phaseEmpty) + ", RMSE (/255)",
           rmse);
    EXPECT_EQ(rmse, 0.0) << t;
    EXPECT_GT(unionEmpty, 0.3) << t;
    EXPECT_GT(phaseEmpty, unionEmpty) << t;
  }
}

TEST(PhaseTextureSet, EachPhaseIsUploadedOnceWhateverThePhasesShown) {
  const int n = 5;
  Scene scene;
  scene.mapper()->SetPhaseSeries(std::make_shared<const PhaseSeries>(beatingSeries(n)));
  scene.render();
  EXPECT_EQ(scene.mapper()->GetVolumeUploadCount(), n);
  for (int frame = 0; frame < 20; ++frame) {
    scene.mapper()->SetCardiacTime(frame / 20.0);
    scene.render();
  }
  EXPECT_EQ(scene.mapper()->GetVolumeUploadCount(), n);
  EXPECT_EQ(scene.mapper()->GetPhaseTextureBytes(),
            static_cast<std::size_t>(n) * kSize * kSize * kSize * 2);
}

TEST(PhaseTextureSet, SmallSeriesStaysResidentUnderTheDefaultBudget) {
  Scene scene;
  scene.mapper()->SetPhaseSeries(beatingSeries(3));
  scene.render();
  const std::string residency = scene.mapper()->GetPhaseResidency();
  std::cout << "[ phases ] default residency: " << residency << "\n";
  EXPECT_EQ(residency.rfind("all 3 phases resident", 0), 0u) << residency;
}

TEST(PhaseTextureSet, OverBudgetARingFilledAheadDrawsWhatAllPhasesResidentDraw) {
  const int n = 5;
  const std::size_t phaseBytes = std::size_t{kSize} * kSize * kSize * 2;
  const auto series = std::make_shared<const PhaseSeries>(beatingSeries(n));
  Scene resident, ring, syncRing;
  resident.mapper()->SetPhaseSeries(series);
  ring.mapper()->SetPhaseSeries(series);
  ring.mapper()->SetPhaseMemoryBudget(3 * phaseBytes);
  ring.mapper()->SetStreamingPrefetchToAlways();
  syncRing.mapper()->SetPhaseSeries(series);
  syncRing.mapper()->SetPhaseMemoryBudget(3 * phaseBytes);
  syncRing.mapper()->SetStreamingPrefetchToNever();
  // Playing forward across the whole cycle and on into the next, blending as the viewer does:
  // each frame through the ring (with or without pixel buffers) must equal the frame with every
  // phase resident.
  double worst = 0, worstSync = 0;
  for (int frame = 0; frame < 24; ++frame) {
    resident.mapper()->SetCardiacTime(frame / 20.0);
    ring.mapper()->SetCardiacTime(frame / 20.0);
    syncRing.mapper()->SetCardiacTime(frame / 20.0);
    const RgbaImage expected = resident.render();
    worst = std::max(worst, rmse255(ring.render(), expected));
    worstSync = std::max(worstSync, rmse255(syncRing.render(), expected));
  }
  report("ring vs all resident, worst frame RMSE (/255)", worst);
  report("ring without pixel buffers vs all resident, worst frame RMSE (/255)", worstSync);
  EXPECT_EQ(worst, 0.0);
  EXPECT_EQ(worstSync, 0.0);
  EXPECT_EQ(syncRing.mapper()->GetPrefetchedUploadCount(), 0);
  EXPECT_EQ(syncRing.mapper()->GetVolumeUploadCount(), 3 + 5);  // 0-2, then 3, 4, 0, 1, 2
  EXPECT_NE(ring.mapper()->GetPhaseResidency().find("ring of 3 of 5"), std::string::npos)
      << ring.mapper()->GetPhaseResidency();
  EXPECT_EQ(ring.mapper()->GetPhaseTextureBytes(), 3 * phaseBytes);
  // Only the first frame uploaded what it showed itself (phases 0 and 1); every later phase came
  // through a pixel buffer filled ahead: 2, 3, 4, 0, 1 and 2 again as the next cycle's ring
  // forms (that last one may still be copying).
  EXPECT_EQ(ring.mapper()->GetSynchronousUploadCount(), 2);
  EXPECT_GE(ring.mapper()->GetPrefetchedUploadCount(), 5);
  EXPECT_LE(ring.mapper()->GetPrefetchedUploadCount(), 6);
  EXPECT_EQ(resident.mapper()->GetVolumeUploadCount(), n);
  EXPECT_EQ(resident.mapper()->GetPrefetchedUploadCount(), 0);
}

TEST(PhaseTextureSet, AJumpOutsideTheRingUploadsTheBracketItNeedsAndDrawsIt) {
  const int n = 8;
  const std::size_t phaseBytes = std::size_t{kSize} * kSize * kSize * 2;
  const PhaseSeries series = beatingSeries(n);
  Scene scene;
  scene.mapper()->SetPhaseSeries(series);
  scene.mapper()->SetPhaseMemoryBudget(3 * phaseBytes);
  scene.mapper()->SetStreamingPrefetchToAlways();
  scene.render();  // phase 0: 0 and 1 uploaded, 2 and 3 staged ahead
  EXPECT_EQ(scene.mapper()->GetSynchronousUploadCount(), 2);
  scene.mapper()->SetCardiacTime((5 + 0.5) / n);  // phases 5 and 6, far from what was staged
  const double rmse = rmse255(
      scene.render(), renderAlone(blended(series.phase(5).volume, series.phase(6).volume, 0.5)));
  report("after a jump, RMSE vs CPU-blended volume (/255)", rmse);
  EXPECT_LE(rmse, 0.5);
  EXPECT_EQ(scene.mapper()->GetSynchronousUploadCount(), 4);
  // Phase 7 joins the ring once its copy has finished; the ring never exceeds the budget.
  EXPECT_GE(scene.mapper()->GetPhaseTextureBytes(), 2 * phaseBytes);
  EXPECT_LE(scene.mapper()->GetPhaseTextureBytes(), 3 * phaseBytes);
}

TEST(PhaseTextureSet, AutoPrefetchUsesPixelBuffersOnlyWhereTransfersRunBesideTheCpu) {
  const std::size_t phaseBytes = std::size_t{kSize} * kSize * kSize * 2;
  Scene scene;
  scene.mapper()->SetPhaseSeries(beatingSeries(5));
  scene.mapper()->SetPhaseMemoryBudget(3 * phaseBytes);
  EXPECT_EQ(scene.mapper()->GetStreamingPrefetch(), vtkCardiacRaycastMapper::PREFETCH_AUTO);
  scene.render();  // leaves the context current
  const std::string renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const bool beside = PhasePrefetcher::transfersRunBesideTheCpu();
  if (renderer.find("llvmpipe") != std::string::npos) {
    EXPECT_FALSE(beside) << renderer;
  }
  const std::string residency = scene.mapper()->GetPhaseResidency();
  std::cout << "[ phases ] " << renderer << ": " << residency << "\n";
  EXPECT_EQ(residency.find("filled ahead") != std::string::npos, beside) << residency;
  EXPECT_EQ(residency.find("uploaded as each phase enters it") != std::string::npos, !beside);
}

TEST(PhaseTextureSet, InputPathWorksAgainAfterTheSeriesIsRemoved) {
  Scene scene;
  scene.mapper()->SetPhaseSeries(beatingSeries(2));
  scene.render();
  scene.mapper()->RemovePhaseSeries();
  EXPECT_FALSE(scene.mapper()->HasPhaseSeries());
  EXPECT_EQ(scene.mapper()->GetDataSetInput(), nullptr);
  scene.setInput(beatingPhase(3));
  EXPECT_LE(rmse255(scene.render(), renderAlone(beatingPhase(3))), 0.5);
}

TEST(PhaseTextureSet, RefusesPhasesOfDifferentGeometry) {
  const auto first = toVtkImage(beatingPhase(0));
  const auto smaller = toVtkImage(Volume(cube(16), -1000));
  try {
    PhaseTextureSet::seriesFromImages({first, smaller}, {0.0, 50.0});
    FAIL() << "a 16^3 phase after a 32^3 one was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("phase 1"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("dimensions"), std::string::npos) << e.what();
  }
  const auto shifted = toVtkImage(beatingPhase(1));
  shifted->SetSpacing(1.0, 1.0, 2.0);
  EXPECT_THROW(PhaseTextureSet::seriesFromImages({first, shifted}, {0.0, 50.0}),
               std::invalid_argument);
  const auto same = toVtkImage(beatingPhase(1));
  EXPECT_EQ(PhaseTextureSet::seriesFromImages({first, same}, {0.0, 50.0}).size(), 2u);
  // Through PhaseSeries itself.
  PhaseSeries series;
  series.add(beatingPhase(0), 0.0);
  EXPECT_THROW(series.add(Volume(cube(16), -1000), 50.0), std::invalid_argument);
}

TEST(PhaseTextureSet, BadPhaseRequestsAreClearErrors) {
  vtkNew<vtkCardiacRaycastMapper> mapper;
  EXPECT_THROW(mapper->SetCardiacTime(0.5), std::logic_error);
  EXPECT_THROW(mapper->SetPhaseSeries(PhaseSeries()), std::invalid_argument);
  mapper->SetPhaseSeries(beatingSeries(3));
  try {
    mapper->SetPhase(3);
    FAIL() << "phase 3 of 3 was accepted";
  } catch (const std::out_of_range& e) {
    EXPECT_NE(std::string(e.what()).find("3 phases"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace cardio
