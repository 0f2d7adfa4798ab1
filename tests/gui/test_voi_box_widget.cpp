// The VOI box widget's mouse handling on a real CardiacScene (no window: the press and drag
// logic needs only the renderer's camera): a press on a face handle is taken and a drag moves
// that face in the scene's multiresolution, keeping n and the adjustment; Shift moves the box;
// a press off the handles, or without a VOI, is left to the camera.
#include <gtest/gtest.h>

#include <vtkCamera.h>
#include <vtkMatrix4x4.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <memory>

#include "VoiBoxWidget.h"
#include "core/raycast/VoiStepPolicy.h"
#include "io/volume/SeriesLoader.h"
#include "render/CardiacScene.h"

using namespace cardio;

namespace {

constexpr int kWidth = 400, kHeight = 300;

// The same world -> screen mapping the widget uses (the renderer's full viewport).
ScreenProjection projection(const CardiacScene& scene) {
  vtkMatrix4x4* m = scene.renderer()->GetActiveCamera()->GetCompositeProjectionTransformMatrix(
      static_cast<double>(kWidth) / kHeight, -1, 1);
  std::array<double, 16> worldToNdc;
  std::copy(&m->Element[0][0], &m->Element[0][0] + 16, worldToNdc.begin());
  return ScreenProjection(worldToNdc, 0, 0, kWidth, kHeight);
}

struct Fixture {
  CardiacScene scene{std::make_shared<const PhaseSeries>(loadSeries("phantom:size=32,phases=2"))};
  Fixture() {
    const auto [low, high] = VoiStepPolicy::centredBox(scene.geometry(), 0.2);
    scene.setMultiresolution(VoiStepPolicy(low, high, 4, MultiresAdjust::Lambda, 2.2));
  }
};

}  // namespace

TEST(VoiBoxWidget, DraggingAFaceHandleMovesThatFaceInTheScene) {
  Fixture f;
  const VoiStepPolicy before = *f.scene.multiresolution();
  const VoiBox box = VoiBoxWidget::boxOf(f.scene);
  const ScreenProjection p = projection(f.scene);
  const auto handle = p.project(box.handle(1));  // the +x face
  ASSERT_TRUE(handle);
  VoiBoxWidget widget;
  ASSERT_TRUE(widget.press(f.scene, true, handle->x, handle->y, false, kWidth, kHeight));
  EXPECT_TRUE(widget.dragging());
  // 15 pixels along the x axis's screen direction.
  Vec3 ahead = box.handle(1);
  ahead[0] += 1;
  const auto a = p.project(ahead);
  const double l = std::hypot(a->x - handle->x, a->y - handle->y);
  widget.moveTo(f.scene, handle->x + 15 * (a->x - handle->x) / l,
                handle->y + 15 * (a->y - handle->y) / l, kWidth, kHeight);
  widget.release();
  const VoiStepPolicy& after = *f.scene.multiresolution();
  EXPECT_GT(after.high()[0], before.high()[0] + 0.5) << "the +x face moved out";
  EXPECT_DOUBLE_EQ(after.low()[0], before.low()[0]);
  EXPECT_DOUBLE_EQ(after.high()[1], before.high()[1]);
  EXPECT_EQ(after.n(), 4);
  EXPECT_EQ(after.adjust(), MultiresAdjust::Lambda);
  EXPECT_DOUBLE_EQ(after.lambda(), 2.2);
  EXPECT_FALSE(widget.dragging());
}

TEST(VoiBoxWidget, ShiftMovesTheWholeBoxAndOffHandlePressesGoToTheCamera) {
  Fixture f;
  const VoiStepPolicy before = *f.scene.multiresolution();
  const ScreenProjection p = projection(f.scene);
  const auto handle = p.project(VoiBoxWidget::boxOf(f.scene).handle(3));  // the +y face
  ASSERT_TRUE(handle);
  VoiBoxWidget widget;
  ASSERT_TRUE(widget.press(f.scene, true, handle->x, handle->y, true, kWidth, kHeight));
  widget.moveTo(f.scene, handle->x + 20, handle->y + 10, kWidth, kHeight);
  const VoiStepPolicy& after = *f.scene.multiresolution();
  double moved = 0;
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(after.high()[a] - after.low()[a], before.high()[a] - before.low()[a], 1e-9);
    moved += std::abs(after.low()[a] - before.low()[a]);
  }
  EXPECT_GT(moved, 0.5) << "the box moved, its size kept";
  widget.release();
  EXPECT_FALSE(widget.press(f.scene, true, 1, 1, false, kWidth, kHeight)) << "a corner: no handle";
  EXPECT_FALSE(widget.press(f.scene, false, handle->x, handle->y, false, kWidth, kHeight))
      << "not shown in stereo";
  f.scene.setMultiresolution(std::nullopt);
  EXPECT_FALSE(VoiBoxWidget::shown(f.scene, true));
  EXPECT_FALSE(widget.press(f.scene, true, handle->x, handle->y, false, kWidth, kHeight));
}
