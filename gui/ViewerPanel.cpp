#include "ViewerPanel.h"

#include <imgui.h>

#include <algorithm>

#include "core/TransferFunction.h"
#include "render/CardiacScene.h"

namespace cardio {

ViewerPanel::ViewerPanel() : presetNames_(TransferFunction::presetNames()) {
  const auto cardiac = std::find(presetNames_.begin(), presetNames_.end(), "cardiac");
  preset_ = cardiac == presetNames_.end() ? 0 : static_cast<int>(cardiac - presetNames_.begin());
}

void ViewerPanel::draw(CineClock& clock, CardiacScene& scene, double framesPerSecond,
                       CineClock::Clock::time_point now) {
  ImGui::SetNextWindowPos(ImVec2(12, 12), ImGuiCond_FirstUseEver);
  ImGui::Begin("cardio4d", nullptr, ImGuiWindowFlags_AlwaysAutoResize);

  const std::size_t k = clock.phaseIndex(now);
  ImGui::Text("phase       %zu / %zu  (%.0f %% R-R)", k + 1, clock.phaseCount(),
              clock.phasePercent(k));
  ImGui::Text("cardiac time %6.0f ms of %.0f", clock.cardiacTimeMs(now), clock.rrIntervalMs());
  ImGui::Text("frame rate  %6.1f fps", framesPerSecond);

  float bpm = static_cast<float>(clock.heartRateBpm());
  if (ImGui::SliderFloat("HR (bpm)", &bpm, 40.0f, 180.0f, "%.0f")) clock.setHeartRate(bpm, now);

  if (ImGui::Button(clock.paused() ? "Play" : "Pause", ImVec2(80, 0))) {
    if (clock.paused())
      clock.resume(now);
    else
      clock.pause(now);
  }
  if (clock.paused()) {
    ImGui::SameLine();
    if (ImGui::ArrowButton("##previous", ImGuiDir_Left)) clock.stepPhase(-1);
    ImGui::SameLine();
    if (ImGui::ArrowButton("##next", ImGuiDir_Right)) clock.stepPhase(1);
  }

  if (ImGui::BeginCombo("transfer fn", presetNames_[preset_].c_str())) {
    for (int i = 0; i < static_cast<int>(presetNames_.size()); ++i) {
      if (ImGui::Selectable(presetNames_[i].c_str(), i == preset_) && i != preset_) {
        preset_ = i;
        scene.setTransferFunction(TransferFunction::preset(presetNames_[i]));
      }
    }
    ImGui::EndCombo();
  }
  bool crop = scene.cropToHeart();
  if (ImGui::Checkbox("crop to heart", &crop)) scene.setCropToHeart(crop);
  ImGui::SameLine();
  bool shading = scene.shading();
  if (ImGui::Checkbox("shading", &shading)) scene.setShading(shading);
  ImGui::SameLine();
  if (ImGui::Button("reset view")) scene.resetCamera();
  ImGui::TextDisabled("drag: rotate  right/wheel: zoom  middle: pan");
  ImGui::TextDisabled("space: pause  arrows: step  q/Esc: quit");
  ImGui::End();
}

}  // namespace cardio
