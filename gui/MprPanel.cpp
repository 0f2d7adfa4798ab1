#include "MprPanel.h"

#include <imgui.h>

#include <algorithm>

#include "Layout.h"
#include "PlaneOutlines.h"
#include "io/PresetLibrary.h"

namespace cardio {

namespace {

const char* const kLayouts[] = {"2x2", "1x3", "single"};
const SlabMode kModes[] = {SlabMode::Thin, SlabMode::Mip, SlabMode::MinIp, SlabMode::Mean};

}  // namespace

MprPanel::MprPanel() : presets_(PresetLibrary::standard().windowLevelNames()) {}

void MprPanel::setHome(float left, float top, bool collapsed) {
  home_[0] = left;
  home_[1] = top;
  startCollapsed_ = collapsed;
}

void MprPanel::drawWindowLevel(Layout& layout) {
  WindowLevel& wl = layout.windowLevel();
  std::string shown = "custom";
  for (const std::string& name : presets_) {
    const WindowLevel& preset = PresetLibrary::standard().windowLevel(name);
    if (preset.window == wl.window && preset.level == wl.level) shown = name;
  }
  if (ImGui::BeginCombo("W/L preset", shown.c_str())) {
    for (const std::string& name : presets_)
      if (ImGui::Selectable(name.c_str())) wl = PresetLibrary::standard().windowLevel(name);
    ImGui::EndCombo();
  }
  float window = static_cast<float>(wl.window), level = static_cast<float>(wl.level);
  if (ImGui::DragFloat("window", &window, 4.0f, 1.0f, 5000.0f, "%.0f HU")) {
    wl.window = std::max(1.0f, window);
  }
  if (ImGui::DragFloat("level", &level, 4.0f, -2000.0f, 3000.0f, "%.0f HU")) {
    wl.level = level;
  }
}

void MprPanel::drawViews(Layout& layout) {
  for (const auto& view : layout.views()) {
    ImGui::PushID(view->name().c_str());
    ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(view->colour()), "%-8s",
                       view->name().c_str());
    ImGui::SameLine();
    ImGui::SetNextItemWidth(70);
    int mode = 0;
    for (int m = 0; m < 4; ++m)
      if (kModes[m] == view->slabMode()) mode = m;
    if (ImGui::Combo("##mode", &mode, "thin\0MIP\0MinIP\0mean\0"))
      view->setSlab(view->slabMm() > 0 || kModes[mode] == SlabMode::Thin ? view->slabMm() : 10.0,
                    kModes[mode]);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(90);
    float slab = static_cast<float>(view->slabMm());
    if (ImGui::SliderFloat("##slab", &slab, 0.0f, 50.0f, "%.1f mm"))
      view->setSlab(slab, view->slabMode());
    ImGui::SameLine();
    ImGui::SetNextItemWidth(70);
    float zoom = static_cast<float>(view->zoom());
    if (ImGui::SliderFloat("##zoom", &zoom, 0.25f, 8.0f, "x%.2f")) view->setZoom(zoom);
    ImGui::SameLine();
    ImGui::TextDisabled("%.1f ms", view->lastResliceMs());
    ImGui::PopID();
  }
}

void MprPanel::draw(Layout& layout, PlaneOutlines& outlines) {
  ImGui::SetNextWindowPos(ImVec2(home_[0], home_[1]), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowCollapsed(startCollapsed_, ImGuiCond_FirstUseEver);
  ImGui::Begin("MPR", nullptr, ImGuiWindowFlags_AlwaysAutoResize);
  for (const char* name : kLayouts) {
    if (ImGui::RadioButton(name, layout.layout() == name)) layout.setLayout(name);
    ImGui::SameLine();
  }
  ImGui::NewLine();
  drawWindowLevel(layout);
  ImGui::TextDisabled("view     slab mode, thickness, zoom, reslice time");
  drawViews(layout);
  bool shown = outlines.visible();
  if (ImGui::Checkbox("planes in 3D", &shown)) outlines.setVisible(shown);
  ImGui::SameLine();
  if (ImGui::Button("reset obliques (r)")) layout.crosshair().reset();
  const Vec3& c = layout.crosshair().crosshair();
  ImGui::Text("crosshair (%.1f, %.1f, %.1f) mm LPS", c[0], c[1], c[2]);
  ImGui::TextDisabled("left: move crosshair, drag a line: rotate  right-drag: W/L");
  ImGui::TextDisabled("wheel/PageUp/PageDown: slice  ctrl+wheel: zoom  double click: maximise");
  ImGui::End();
}

}  // namespace cardio
