// CardiacScene renders offscreen (needs an X display: Xvfb in CI).
#include <gtest/gtest.h>

#include <vtkImageData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>
#include <vtkCamera.h>
#include <vtkPointData.h>

#include <cmath>
#include <stdexcept>

#include "core/PhaseSeries.h"
#include "render/CardiacScene.h"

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

// Red channel of an offscreen render of the scene's current phase, `size` x `size`.
std::vector<unsigned char> renderRed(CardiacScene& scene, int size) {
  auto window = vtkSmartPointer<vtkRenderWindow>::New();
  window->SetOffScreenRendering(1);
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
  std::vector<unsigned char> red(static_cast<std::size_t>(size) * size);
  for (std::size_t i = 0; i < red.size(); ++i) red[i] = rgb->GetValue(3 * i);
  window->RemoveRenderer(scene.renderer());
  return red;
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

TEST(CardiacScene, RejectsEmptySeriesAndBadPhase) {
  EXPECT_THROW(CardiacScene{PhaseSeries{}}, std::invalid_argument);
  CardiacScene scene(ballSeries());
  EXPECT_EQ(scene.phaseCount(), 2u);
  EXPECT_DOUBLE_EQ(scene.phasePercent(1), 40.0);
  EXPECT_THROW(scene.showPhase(2), std::out_of_range);
}

}  // namespace
}  // namespace cardio
