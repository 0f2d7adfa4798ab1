// CardiacScene renders offscreen (needs an X display: Xvfb in CI).
#include <gtest/gtest.h>

#include <vtkImageData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>
#include <vtkCamera.h>
#include <vtkAbstractVolumeMapper.h>
#include <vtkVolume.h>
#include <vtkPointData.h>

#include <cmath>
#include <iostream>
#include <stdexcept>

#include "core/PhaseSeries.h"
#include "render/CardiacScene.h"
#include "render/SharedXDisplay.h"
#include "support/WindowRgb.h"
#include "render/vtkCardiacRaycastMapper.h"
#include "io/PresetLibrary.h"

namespace cardio {
namespace {

// Two phases of a contrast-filled ball (400 HU) in air: a large one (end diastole) and a small
// one (end systole), 32^3 voxels at 1 mm.
PhaseSeries ballSeries() {
  VolumeGeometry g;
  g.dimensions = {32, 32, 32};
  g.origin = {-15.5, -15.5, -15.5};
  PhaseSeries series(800.0);
  const double radiusMm[2] = {13.0, 6.0};
  for (int p = 0; p < 2; ++p) {
    Volume v(g);
    for (int k = 0; k < 32; ++k)
      for (int j = 0; j < 32; ++j)
        for (int i = 0; i < 32; ++i) {
          const Vec3 w = g.voxelToWorld({double(i), double(j), double(k)});
          if (std::hypot(w[0], w[1], w[2]) < radiusMm[p]) v.at(i, j, k) = 400;
        }
    series.add(std::move(v), p * 40.0);
  }
  return series;
}

// RGB bytes (row 0 at the bottom) of an offscreen render of the scene, `size` x `size`.
std::vector<unsigned char> renderRgb(CardiacScene& scene, int size) {
  auto window = vtkSmartPointer<vtkRenderWindow>::New();
  attachSharedXDisplay(window);
  window->SetOffScreenRendering(1);
  // HWRC reads the opaque depth, which it does not get from a multisampled framebuffer.
  window->SetMultiSamples(0);
  window->SetSize(size, size);
  window->AddRenderer(scene.renderer());
  window->Render();
  auto grab = vtkSmartPointer<vtkWindowToImageFilter>::New();
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  vtkUnsignedCharArray* rgb =
      vtkUnsignedCharArray::SafeDownCast(grab->GetOutput()->GetPointData()->GetScalars());
  std::vector<unsigned char> bytes(rgb->GetPointer(0), rgb->GetPointer(0) + 3 * size * size);
  window->RemoveRenderer(scene.renderer());
  return bytes;
}

// Red channel of an offscreen render of the scene's current phase, `size` x `size`.
std::vector<unsigned char> renderRed(CardiacScene& scene, int size) {
  const std::vector<unsigned char> rgb = renderRgb(scene, size);
  std::vector<unsigned char> red(rgb.size() / 3);
  for (std::size_t i = 0; i < red.size(); ++i) red[i] = rgb[3 * i];
  return red;
}

double rmse255(const std::vector<unsigned char>& a, const std::vector<unsigned char>& b) {
  double sum = 0;
  for (std::size_t i = 0; i < a.size(); ++i) sum += (double(a[i]) - b[i]) * (double(a[i]) - b[i]);
  return std::sqrt(sum / a.size());
}

// RMSE over the volume's footprint: the pixels where either image differs from `background`
// (the scene drawn with nothing visible), so that the many equal background pixels do not
// dilute the error.
double footprintRmse255(const std::vector<unsigned char>& a, const std::vector<unsigned char>& b,
                        const std::vector<unsigned char>& background) {
  double sum = 0;
  std::size_t count = 0;
  for (std::size_t p = 0; p + 2 < a.size(); p += 3) {
    bool seen = false;
    for (int ch = 0; ch < 3; ++ch)
      seen |= a[p + ch] != background[p + ch] || b[p + ch] != background[p + ch];
    if (!seen) continue;
    for (int ch = 0; ch < 3; ++ch)
      sum += (double(a[p + ch]) - b[p + ch]) * (double(a[p + ch]) - b[p + ch]);
    count += 3;
  }
  return count ? std::sqrt(sum / count) : 0.0;
}

// A scene drawn with a transfer function that shows nothing: the gradient background alone
// (it does not depend on the camera or the series).
std::vector<unsigned char> backgroundImage(int size) {
  TransferFunction invisible;
  invisible.addOpacity(-1024, 0.0);
  invisible.addColor(-1024, {1.0, 1.0, 1.0});
  CardiacScene blank(ballSeries(), invisible);
  return renderRgb(blank, size);
}

int litPixels(const std::vector<unsigned char>& red) {
  int count = 0;
  for (unsigned char v : red) count += v > 60;
  return count;
}

TEST(CardiacScene, HeartIsVisibleInTheCentreOverADarkBackground) {
  CardiacScene scene(ballSeries());
  const int n = 96;
  const auto red = renderRed(scene, n);
  // Centre: the ball, bright (cardiac preset colours 400 HU orange-white). Corners: the dark
  // background (at most 0.08 of full scale).
  int centreMin = 255;
  for (int y = n / 2 - 4; y < n / 2 + 4; ++y)
    for (int x = n / 2 - 4; x < n / 2 + 4; ++x)
      centreMin = std::min<int>(centreMin, red[y * n + x]);
  EXPECT_GT(centreMin, 100);
  for (int corner : {0, n - 1, n * (n - 1), n * n - 1}) EXPECT_LT(red[corner], 30) << corner;
}

TEST(CardiacScene, PhasesBeat) {
  CardiacScene scene(ballSeries());
  const int n = 96;
  const auto diastole = renderRed(scene, n);
  scene.showPhase(1);
  EXPECT_EQ(scene.shownPhase(), 1u);
  const auto systole = renderRed(scene, n);
  // The small ball covers far fewer pixels than the large one: count lit pixels in each.
  EXPECT_GT(litPixels(diastole), 2 * litPixels(systole));
  EXPECT_GT(litPixels(systole), 20);
  scene.showPhase(0);
  EXPECT_EQ(renderRed(scene, n), diastole);
}

// One phase: a contrast ball (radius 8 mm at (-6, 4, 0)) and a bone bar (900 HU) along z at
// x 16..20 mm, in 48^3 voxels at 1 mm.
PhaseSeries ballAndBone() {
  VolumeGeometry g;
  g.dimensions = {48, 48, 48};
  g.origin = {-23.5, -23.5, -23.5};
  Volume v(g);
  for (int k = 0; k < 48; ++k)
    for (int j = 0; j < 48; ++j)
      for (int i = 0; i < 48; ++i) {
        const Vec3 w = g.voxelToWorld({double(i), double(j), double(k)});
        if (std::hypot(w[0] + 6, w[1] - 4, w[2]) < 8) v.at(i, j, k) = 400;
        if (w[0] > 16 && w[0] < 20 && std::abs(w[1]) < 2) v.at(i, j, k) = 900;
      }
  PhaseSeries series;
  series.add(std::move(v), 0.0);
  return series;
}

TEST(CardiacScene, FramesTheBloodPoolAndCropsAwayBone) {
  CardiacScene scene(ballAndBone());
  const auto& b = scene.heartBounds();
  // The ball's voxels span centre +-7.5 mm; the 6 % tails trim a little off each end.
  const double centre[3] = {-6, 4, 0};
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR((b[2 * a] + b[2 * a + 1]) / 2, centre[a], 1.0) << a;
    EXPECT_GT(b[2 * a + 1] - b[2 * a], 8.0) << a;
    EXPECT_LT(b[2 * a + 1] - b[2 * a], 16.0) << a;
  }
  // Step back so the bar is in view, then compare with and without the crop.
  scene.renderer()->GetActiveCamera()->Zoom(0.25);
  const int n = 96;
  const int uncropped = litPixels(renderRed(scene, n));
  scene.setCropToHeart(true);
  EXPECT_TRUE(scene.cropToHeart());
  const int cropped = litPixels(renderRed(scene, n));
  // The bar (48 x 4 mm) covers more of the image than the ball (16 mm across).
  EXPECT_GT(uncropped, 2 * cropped);
  EXPECT_GT(cropped, 20);
}

TEST(CardiacScene, WithoutContrastBloodFramesTheWholeVolume) {
  VolumeGeometry g;
  g.dimensions = {16, 16, 16};
  PhaseSeries series;
  series.add(Volume(g, 40), 0.0);
  CardiacScene scene(series);
  const std::array<double, 6> whole{0, 15, 0, 15, 0, 15};
  EXPECT_EQ(scene.heartBounds(), whole);
}

// HWRC and SOFTRC implement the same optics (RENDERING.md) and must agree to 8-bit rounding,
// SOFTRC's image blended over the same gradient background; stock VTK differs more (its own
// sampling, opacity correction and no pre-integration).
TEST(CardiacScene, HwrcVtkGpuAndSoftrcShowTheSameImage) {
  CardiacScene scene(ballAndBone());
  scene.setJitter(false);
  ASSERT_FALSE(scene.shading());
  const int n = 96;
  EXPECT_EQ(scene.mapper(), SceneMapper::Hwrc);
  const auto hwrc = renderRgb(scene, n);
  scene.setMapper(SceneMapper::VtkGpu);
  const auto vtkGpu = renderRgb(scene, n);
  scene.setMapper(SceneMapper::Softrc);
  const auto softrc = renderRgb(scene, n);
  EXPECT_EQ(scene.softrcRenderCount(), 1);
  // Not two empty backgrounds: the ball lights a good part of every image.
  std::vector<unsigned char> red(n * n);
  for (const auto* image : {&hwrc, &vtkGpu, &softrc}) {
    for (int i = 0; i < n * n; ++i) red[i] = (*image)[3 * i];
    EXPECT_GT(litPixels(red), n * n / 20);
  }
  const std::vector<unsigned char> background = backgroundImage(n);
  const double hwSoft = footprintRmse255(hwrc, softrc, background);
  const double hwVtk = footprintRmse255(hwrc, vtkGpu, background);
  EXPECT_LT(hwSoft, 1.0);  // over the footprint, at 8-bit rounding
  EXPECT_LT(hwVtk, 12.0);
  std::cout << "[ scene ] footprint RMSE hwrc-softrc " << hwSoft << "/255, hwrc-vtk-gpu " << hwVtk
            << "/255\n";
}

// The viewer opens on the heart alone: SOFTRC crops a copy of each phase to the same voxel box.
TEST(CardiacScene, HwrcAndSoftrcCropAlike) {
  CardiacScene scene(ballAndBone());
  scene.setJitter(false);
  scene.setCropToHeart(true);
  scene.renderer()->GetActiveCamera()->Zoom(0.5);
  const int n = 96;
  const auto hwrc = renderRgb(scene, n);
  scene.setMapper(SceneMapper::Softrc);
  const auto softrc = renderRgb(scene, n);
  std::vector<unsigned char> red(n * n);
  for (int i = 0; i < n * n; ++i) red[i] = softrc[3 * i];
  EXPECT_GT(litPixels(red), 20);
  // Over the footprint only, at 8-bit rounding (the two blend into 8 bits differently).
  const double e = footprintRmse255(hwrc, softrc, backgroundImage(n));
  EXPECT_LT(e, 1.0);
  std::cout << "[ scene ] cropped: footprint RMSE hwrc-softrc " << e << "/255\n";
}

TEST(CardiacScene, SwitchingMapperKeepsThePhase) {
  CardiacScene scene(ballSeries());
  const int n = 96;
  scene.showPhase(1);
  const int systole = litPixels(renderRed(scene, n));
  for (SceneMapper m : {SceneMapper::VtkGpu, SceneMapper::Softrc, SceneMapper::Hwrc}) {
    scene.setMapper(m);
    EXPECT_EQ(scene.mapper(), m);
    EXPECT_EQ(scene.shownPhase(), 1u);
    // The small ball, as HWRC drew it (the large one lights over twice as many pixels).
    EXPECT_NEAR(litPixels(renderRed(scene, n)), systole, 0.1 * systole) << sceneMapperName(m);
  }
}

TEST(CardiacScene, SoftrcRaycastsOnlyWhenTheViewChanges) {
  CardiacScene scene(ballSeries());
  scene.setMapper(SceneMapper::Softrc);
  const int n = 96;
  const auto first = renderRed(scene, n);
  EXPECT_EQ(renderRed(scene, n), first);
  EXPECT_EQ(scene.softrcRenderCount(), 1);
  scene.renderer()->GetActiveCamera()->Azimuth(10.0);
  renderRed(scene, n);
  EXPECT_EQ(scene.softrcRenderCount(), 2);
  scene.showPhase(1);
  EXPECT_NE(renderRed(scene, n), first);
  EXPECT_EQ(scene.softrcRenderCount(), 3);
  scene.setTransferFunction(transferFunctionPreset("cardiac"));
  renderRed(scene, 64);
  EXPECT_EQ(scene.softrcRenderCount(), 4);
}

TEST(CardiacScene, HwrcRunsOnThisGlSoNoFallback) {
  CardiacScene scene(ballSeries());
  auto window = vtkSmartPointer<vtkRenderWindow>::New();
  attachSharedXDisplay(window);
  window->SetOffScreenRendering(1);
  // HWRC reads the opaque depth, which it does not get from a multisampled framebuffer.
  window->SetMultiSamples(0);
  window->SetSize(64, 64);
  window->AddRenderer(scene.renderer());
  EXPECT_EQ(scene.fallBackIfUnsupported(window), "");
  window->Render();
  EXPECT_EQ(scene.fallBackOnFrameError(), "");
  EXPECT_EQ(scene.mapper(), SceneMapper::Hwrc);
  EXPECT_EQ(scene.hwrcProblem(), "");
  window->RemoveRenderer(scene.renderer());
}

TEST(CardiacScene, MapperNamesAndCycle) {
  for (SceneMapper m : {SceneMapper::Hwrc, SceneMapper::VtkGpu, SceneMapper::Softrc})
    EXPECT_EQ(parseSceneMapper(sceneMapperName(m)), m);
  CardiacScene scene(ballSeries());
  for (SceneMapper m : {SceneMapper::VtkGpu, SceneMapper::Softrc, SceneMapper::Hwrc}) {
    scene.cycleMapper();
    EXPECT_EQ(scene.mapper(), m);
  }
  try {
    parseSceneMapper("nonsense");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'nonsense'"), std::string::npos) << e.what();
  }
}

TEST(CardiacScene, RejectsEmptySeriesAndBadPhase) {
  EXPECT_THROW(CardiacScene{PhaseSeries{}}, std::invalid_argument);
  CardiacScene scene(ballSeries());
  EXPECT_EQ(scene.phaseCount(), 2u);
  EXPECT_DOUBLE_EQ(scene.phasePercent(1), 40.0);
  EXPECT_THROW(scene.showPhase(2), std::out_of_range);
}

// One offscreen window kept over several frames (one GL context: HWRC's phase textures stay).
struct SceneWindow {
  CardiacScene& scene;
  vtkSmartPointer<vtkRenderWindow> window = vtkSmartPointer<vtkRenderWindow>::New();

  SceneWindow(CardiacScene& s, int size) : scene(s) {
    attachSharedXDisplay(window);
    window->SetOffScreenRendering(1);
    window->SetMultiSamples(0);
    window->SetSize(size, size);
    window->AddRenderer(scene.renderer());
  }
  ~SceneWindow() { window->RemoveRenderer(scene.renderer()); }

  std::vector<unsigned char> rgb() { return renderedRgb(window); }
};

// Three phases of the ball (radius 13, 6, 9.5 mm at 0, 40, 70 % R-R).
PhaseSeries threeBalls() {
  PhaseSeries two = ballSeries();
  PhaseSeries series(800.0);
  series.add(two.phase(0).volume, 0.0);
  series.add(two.phase(1).volume, 40.0);
  Volume v(two.geometry());
  for (int k = 0; k < 32; ++k)
    for (int j = 0; j < 32; ++j)
      for (int i = 0; i < 32; ++i) {
        const Vec3 w = two.geometry().voxelToWorld({double(i), double(j), double(k)});
        if (std::hypot(w[0], w[1], w[2]) < 9.5) v.at(i, j, k) = 400;
      }
  series.add(std::move(v), 70.0);
  return series;
}

TEST(CardiacScene, HwrcSwitchesPhasesWithoutUploading) {
  CardiacScene scene(threeBalls());
  SceneWindow view(scene, 64);
  auto* hwrc = vtkCardiacRaycastMapper::SafeDownCast(scene.volume()->GetMapper());
  ASSERT_NE(hwrc, nullptr);
  const auto first = view.rgb();
  EXPECT_EQ(hwrc->GetVolumeUploadCount(), 3);  // every phase once
  for (std::size_t k : {1, 2, 0, 2, 1, 0}) {
    scene.showPhase(k);
    view.rgb();
  }
  for (double t : {0.2, 0.55, 0.9}) {
    scene.showCardiacTime(t);
    view.rgb();
  }
  EXPECT_EQ(hwrc->GetVolumeUploadCount(), 3);
  scene.showPhase(0);
  EXPECT_EQ(view.rgb(), first);
  EXPECT_NE(scene.phaseResidency().find("all 3 phases resident"), std::string::npos)
      << scene.phaseResidency();
}

TEST(CardiacScene, HwrcCardiacTimeBlendsBetweenPhases) {
  CardiacScene scene(ballSeries());
  scene.setJitter(false);
  SceneWindow view(scene, 96);
  scene.showPhase(0);
  const auto diastole = view.rgb();
  scene.showPhase(1);
  const auto systole = view.rgb();
  // At a phase's own R-R position the blend is that phase alone.
  scene.showCardiacTime(0.4);
  const double atSystole = rmse255(view.rgb(), systole);
  scene.showCardiacTime(0.0);
  const double atDiastole = rmse255(view.rgb(), diastole);
  std::cout << "rmse (0..255) showCardiacTime vs showPhase: " << atSystole << ", " << atDiastole
            << "\n";
  EXPECT_LT(atSystole, 0.01);
  EXPECT_LT(atDiastole, 0.01);
  // Halfway (20 % R-R) the ball shell between 6 and 13 mm is at 200 HU: unlike either phase.
  scene.showCardiacTime(0.2);
  const auto halfway = view.rgb();
  std::cout << "rmse (0..255) halfway vs diastole, systole: " << rmse255(halfway, diastole) << ", "
            << rmse255(halfway, systole) << "\n";
  EXPECT_GT(rmse255(halfway, diastole), 2.0);
  EXPECT_GT(rmse255(halfway, systole), 2.0);
  EXPECT_DOUBLE_EQ(scene.cardiacTime(), 0.2);
  // Without interpolation the time shows the last phase at or before it.
  scene.setTemporalInterpolation(false);
  EXPECT_FALSE(scene.temporalInterpolation());
  EXPECT_LT(rmse255(view.rgb(), diastole), 0.01);
}

TEST(CardiacScene, OtherMappersShowTheNearerPhaseOfACardiacTime) {
  CardiacScene scene(ballSeries());  // phases at 0 and 40 % R-R
  scene.setMapper(SceneMapper::Softrc);
  scene.showCardiacTime(0.3);
  EXPECT_EQ(scene.shownPhase(), 1u);
  scene.showCardiacTime(0.15);
  EXPECT_EQ(scene.shownPhase(), 0u);
  scene.showCardiacTime(1.85);  // wraps to 85 %: between 40 % and the next beat's 0 %
  EXPECT_DOUBLE_EQ(scene.cardiacTime(), 0.85);
  EXPECT_EQ(scene.shownPhase(), 0u);
  scene.showCardiacTime(0.35);
  EXPECT_EQ(scene.shownPhase(), 1u);
  scene.setTemporalInterpolation(false);  // re-shows 35 %: the phase at or before it
  EXPECT_EQ(scene.shownPhase(), 0u);
  scene.setMapper(SceneMapper::VtkGpu);
  EXPECT_EQ(scene.shownPhase(), 0u);
  EXPECT_THROW(scene.showCardiacTime(std::nan("")), std::invalid_argument);
}

TEST(CardiacScene, MultiresolutionReachesHwrcAndSoftrcWhileTheHeartBeats) {
  CardiacScene scene(ballSeries());
  const auto [low, high] = VoiStepPolicy::centredBox(scene.geometry(), 0.1);
  const VoiStepPolicy policy(low, high, 3, MultiresAdjust::None);
  scene.setMultiresolution(policy);
  auto* hwrc = vtkCardiacRaycastMapper::SafeDownCast(scene.volume()->GetMapper());
  ASSERT_NE(hwrc, nullptr);
  ASSERT_TRUE(hwrc->GetMultiresolution());
  EXPECT_EQ(hwrc->GetMultiresolution()->n(), 3);
  const auto before = renderRgb(scene, 48);
  scene.showCardiacTime(0.3);  // beating: the VOI stays
  EXPECT_TRUE(hwrc->GetMultiresolution());
  scene.setMapper(SceneMapper::Softrc);
  renderRgb(scene, 48);
  const int raycasts = scene.softrcRenderCount();
  scene.setMultiresolution(std::nullopt);  // SOFTRC draws again, without it
  renderRgb(scene, 48);
  EXPECT_EQ(scene.softrcRenderCount(), raycasts + 1);
  EXPECT_FALSE(hwrc->GetMultiresolution());
  EXPECT_FALSE(before.empty());
}

}  // namespace
}  // namespace cardio
