#include "VoiBoxWidget.h"

#include <imgui.h>
#include <vtkCamera.h>
#include <vtkMatrix4x4.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <optional>

#include "core/raycast/VoiStepPolicy.h"
#include "render/CardiacScene.h"

namespace cardio {
namespace {

constexpr double kPickRadius = 8;  // pixels around a handle that take a press
constexpr float kHandleRadius = 5;
constexpr double kMinSideVoxels = 2;

// The scene renderer's camera on the screen: its viewport (VTK's, normalised with y up) in
// window pixels with y down, and the composite projection for that viewport's aspect.
ScreenProjection projectionOf(const CardiacScene& scene, int width, int height) {
  vtkRenderer* renderer = scene.renderer();
  const double* v = renderer->GetViewport();
  const double x = v[0] * width, y = (1 - v[3]) * height;
  const double w = (v[2] - v[0]) * width, h = (v[3] - v[1]) * height;
  vtkMatrix4x4* m = renderer->GetActiveCamera()->GetCompositeProjectionTransformMatrix(
      w / std::max(h, 1.0), -1, 1);
  std::array<double, 16> worldToNdc;
  std::copy(&m->Element[0][0], &m->Element[0][0] + 16, worldToNdc.begin());
  return ScreenProjection(worldToNdc, x, y, w, h);
}

ImVec2 toImGui(const ScreenPoint& p) {
  return ImVec2(static_cast<float>(p.x), static_cast<float>(p.y));
}

}  // namespace

VoiBox VoiBoxWidget::boxOf(const CardiacScene& scene) {
  const VoiStepPolicy& policy = *scene.multiresolution();
  return boxOf(scene, policy.low(), policy.high());
}

VoiBox VoiBoxWidget::boxOf(const CardiacScene& scene, const Vec3& low, const Vec3& high) {
  const auto [fullLow, fullHigh] = VoiStepPolicy::centredBox(scene.geometry(), 1.0);
  const Vec3& s = scene.geometry().spacing;
  double minSide = kMinSideVoxels * std::min({s[0], s[1], s[2]});
  for (int a = 0; a < 3; ++a) minSide = std::min(minSide, fullHigh[a] - fullLow[a]);
  return VoiBox::clampedInto(low, high, fullLow, fullHigh, minSide);
}

bool VoiBoxWidget::shown(const CardiacScene& scene, bool mono) {
  return mono && scene.multiresolution() && scene.mapper() != SceneMapper::VtkGpu;
}

void VoiBoxWidget::draw(const CardiacScene& scene, bool mono, int width, int height) const {
  if (!shown(scene, mono)) return;
  const VoiBox box = boxOf(scene);
  const ScreenProjection projection = projectionOf(scene, width, height);
  ImDrawList* list = ImGui::GetBackgroundDrawList();
  const ImU32 edge = IM_COL32(255, 220, 60, 200), face = IM_COL32(255, 220, 60, 255),
              centre = IM_COL32(80, 200, 255, 255), active = IM_COL32(255, 80, 80, 255);
  for (const auto& e : box.edges()) {
    const std::optional<ScreenPoint> a = projection.project(e[0]), b = projection.project(e[1]);
    if (a && b) list->AddLine(toImGui(*a), toImGui(*b), edge, 1.5f);
  }
  for (int h = 0; h < VoiBox::kHandles; ++h) {
    const std::optional<ScreenPoint> p = projection.project(box.handle(h));
    if (!p) continue;
    const bool dragged = h == handle_ || (wholeBox_ && handle_ >= 0);
    const ImU32 colour = dragged ? active : h == VoiBox::kCentre ? centre : face;
    list->AddCircleFilled(toImGui(*p), kHandleRadius, colour);
  }
}

bool VoiBoxWidget::press(const CardiacScene& scene, bool mono, double x, double y, bool shift,
                         int width, int height) {
  if (!shown(scene, mono)) return false;
  handle_ = boxOf(scene).pick(projectionOf(scene, width, height), {x, y}, kPickRadius);
  wholeBox_ = shift || handle_ == VoiBox::kCentre;
  lastX_ = x;
  lastY_ = y;
  return handle_ >= 0;
}

void VoiBoxWidget::moveTo(CardiacScene& scene, double x, double y, int width, int height) {
  if (handle_ < 0 || !scene.multiresolution()) {
    handle_ = -1;
    return;
  }
  VoiBox box = boxOf(scene);
  const ScreenProjection projection = projectionOf(scene, width, height);
  const ScreenPoint delta{x - lastX_, y - lastY_};
  if (wholeBox_)
    box.dragBox(delta, projection);
  else
    box.dragFace(handle_, delta, projection);
  lastX_ = x;
  lastY_ = y;
  const VoiStepPolicy& policy = *scene.multiresolution();
  scene.setMultiresolution(
      VoiStepPolicy(box.low(), box.high(), policy.n(), policy.adjust(), policy.lambda()));
}

}  // namespace cardio
