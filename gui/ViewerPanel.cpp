#include "ViewerPanel.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>

#include "core/raycast/TransferFunction.h"
#include "StereoDisplay.h"
#include "VoiBoxWidget.h"
#include "core/raycast/VoiStepPolicy.h"
#include "render/CardiacScene.h"
#include "io/PresetLibrary.h"

namespace cardio {

ViewerPanel::ViewerPanel() : presetNames_(transferFunctionPresetNames()) {
  const auto cardiac = std::find(presetNames_.begin(), presetNames_.end(), "cardiac");
  preset_ = cardiac == presetNames_.end() ? 0 : static_cast<int>(cardiac - presetNames_.begin());
}

void ViewerPanel::drawRenderer(CardiacScene& scene) {
  const SceneMapper shown = scene.mapper();
  if (ImGui::BeginCombo("renderer", sceneMapperName(shown).c_str())) {
    for (SceneMapper m : {SceneMapper::Hwrc, SceneMapper::VtkGpu, SceneMapper::Softrc}) {
      const bool usable = m != SceneMapper::Hwrc || scene.hwrcProblem().empty();
      const ImGuiSelectableFlags flags = usable ? 0 : ImGuiSelectableFlags_Disabled;
      if (ImGui::Selectable(sceneMapperName(m).c_str(), m == shown, flags) && m != shown)
        scene.setMapper(m);
    }
    ImGui::EndCombo();
  }
  if (!scene.hwrcProblem().empty()) {
    ImGui::PushTextWrapPos(ImGui::GetFontSize() * 28.0f);
    ImGui::TextColored(ImVec4(1.0f, 0.7f, 0.3f, 1.0f), "%s: using softrc",
                       scene.hwrcProblem().c_str());
    ImGui::PopTextWrapPos();
  }
  // SOFTRC follows RENDERING.md alone: the Phong shading of the GPU renderers is not in it.
  if (scene.mapper() == SceneMapper::Softrc)
    ImGui::TextDisabled("softrc: CPU raycaster, unshaded; redraws when the view changes");
  // Paper 3.7: HWRC keeps the phases on the GPU and binds them per frame.
  if (scene.mapper() == SceneMapper::Hwrc)
    ImGui::TextDisabled("hwrc: %s", scene.phaseResidency().c_str());
}

void ViewerPanel::drawMultiresolution(CardiacScene& scene) {
  if (!ImGui::CollapsingHeader("multiresolution (VOI)")) return;
  const auto [fullLow, fullHigh] = VoiStepPolicy::centredBox(scene.geometry(), 1.0);
  // The box widget may have moved the VOI: the sliders show the scene's box.
  if (scene.multiresolution()) {
    const VoiStepPolicy& policy = *scene.multiresolution();
    multires_ = true;  // e.g. view --voi
    double box = 1, volume = 1;
    for (int a = 0; a < 3; ++a) {
      box *= policy.high()[a] - policy.low()[a];
      volume *= fullHigh[a] - fullLow[a];
      voiCentre_[a] = static_cast<float>(
          (0.5 * (policy.low()[a] + policy.high()[a]) - 0.5 * (fullLow[a] + fullHigh[a])) /
          (fullHigh[a] - fullLow[a]));
    }
    voiFraction_ = static_cast<float>(box / volume);
  }
  bool changed = ImGui::Checkbox("on##multires", &multires_);
  const bool resized = ImGui::SliderFloat("VOI fraction", &voiFraction_, 0.02f, 1.0f, "%.2f");
  const bool moved = ImGui::SliderFloat3("VOI centre", voiCentre_, -0.5f, 0.5f, "%.2f");
  changed |= resized || moved;
  changed |= ImGui::SliderInt("n (large step)", &multiresN_, 2, 6);
  const char* adjusts[] = {"exact", "lambda", "none"};
  changed |= ImGui::Combo("adjustment", &adjust_, adjusts, 3);
  // The paper's λ: from 1.0 in steps of 0.1.
  if (adjust_ == 1) changed |= ImGui::SliderFloat("lambda", &lambda_, 1.0f, 4.0f, "%.1f");
  const float increment = static_cast<float>(VoiStepPolicy::kLambdaIncrement);
  lambda_ = std::round(lambda_ / increment) * increment;
  if (scene.mapper() == SceneMapper::VtkGpu && multires_)
    ImGui::TextDisabled("vtk-gpu has no multiresolution");
  else if (multires_)
    ImGui::TextDisabled("drag the box's handles in the view; Shift or the centre moves it");
  if (!changed) return;
  if (!multires_) {
    scene.setMultiresolution(std::nullopt);
    return;
  }
  // The box as it is (the widget may have given it any shape), resized or moved by the
  // sliders; a centred cube of the fraction when multiresolution is switched on.
  const auto [cubeLow, cubeHigh] = VoiStepPolicy::centredBox(scene.geometry(), voiFraction_);
  VoiBox box = scene.multiresolution() ? VoiBoxWidget::boxOf(scene)
                                       : VoiBoxWidget::boxOf(scene, cubeLow, cubeHigh);
  if (resized) box.scaleTo(std::clamp(static_cast<double>(voiFraction_), 1e-6, 1.0));
  if (moved || !scene.multiresolution()) {
    Vec3 centre;
    for (int a = 0; a < 3; ++a)
      centre[a] = 0.5 * (fullLow[a] + fullHigh[a]) + voiCentre_[a] * (fullHigh[a] - fullLow[a]);
    box.moveCentreTo(centre);
  }
  scene.setMultiresolution(VoiStepPolicy(box.low(), box.high(), multiresN_,
                                         parseMultiresAdjust(adjusts[adjust_]), lambda_));
}

void ViewerPanel::drawPhaseControls(CineClock& clock, CardiacScene& scene,
                                    CineClock::Clock::time_point now) {
  // Choosing a phase freezes the beat there, as stepping does.
  const int shown = static_cast<int>(clock.phaseIndex(now));
  int phase = shown + 1;
  if (ImGui::SliderInt("phase##slider", &phase, 1, static_cast<int>(clock.phaseCount()))) {
    if (!clock.paused()) clock.pause(now);
    clock.stepPhase(phase - 1 - shown);
  }
  bool interpolate = scene.temporalInterpolation();
  if (ImGui::Checkbox("temporal interpolation", &interpolate))
    scene.setTemporalInterpolation(interpolate);
  if (scene.temporalInterpolation() && scene.mapper() != SceneMapper::Hwrc)
    ImGui::TextDisabled("%s draws the nearer phase", sceneMapperName(scene.mapper()).c_str());
}

void ViewerPanel::drawStereo(StereoDisplay& stereo) {
  if (ImGui::BeginCombo("stereo", stereoModeName(stereo.mode()).c_str())) {
    for (StereoMode m : stereoModes()) {
      const bool usable = m != StereoMode::QuadBuffer || stereo.quadBufferAvailable();
      const ImGuiSelectableFlags flags = usable ? 0 : ImGuiSelectableFlags_Disabled;
      if (ImGui::Selectable(stereoModeName(m).c_str(), m == stereo.mode(), flags))
        stereo.setMode(m);
    }
    ImGui::EndCombo();
  }
  if (!stereo.quadBufferAvailable()) ImGui::TextDisabled("quad: this display has no stereo visual");
  if (stereo.mode() == StereoMode::Off) return;
  StereoSettings& s = stereo.settings();
  bool paper = s.preset == StereoPreset::Paper;
  if (ImGui::Checkbox("paper preset (3.5)", &paper))
    s.preset = paper ? StereoPreset::Paper : StereoPreset::Physical;
  if (!paper) {
    float separation = static_cast<float>(s.physical.eyeSeparationMm);
    if (ImGui::SliderFloat("eye separation", &separation, 1.0f, 150.0f, "%.0f mm"))
      s.physical.eyeSeparationMm = separation;
    float focal = static_cast<float>(s.physical.focalMm);
    if (ImGui::SliderFloat("focal", &focal, 0.0f, 2000.0f, focal > 0 ? "%.0f mm" : "focal point"))
      s.physical.focalMm = focal;
  }
  ImGui::TextDisabled("zero parallax at %.0f mm", stereo.zeroParallaxDistance());
}

void ViewerPanel::draw(CineClock& clock, CardiacScene& scene, StereoDisplay& stereo,
                       double framesPerSecond, CineClock::Clock::time_point now) {
  ImGui::SetNextWindowPos(ImVec2(home_[0], home_[1]), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowCollapsed(startCollapsed_, ImGuiCond_FirstUseEver);
  ImGui::Begin("cardio4d", nullptr, ImGuiWindowFlags_AlwaysAutoResize);

  const std::size_t k = clock.phaseIndex(now);
  ImGui::Text("phase       %zu / %zu  (%.0f %% R-R)", k + 1, clock.phaseCount(),
              clock.phasePercent(k));
  ImGui::Text("cardiac time %6.0f ms of %.0f  (%.1f %% R-R)", clock.cardiacTimeMs(now),
              clock.rrIntervalMs(), 100.0 * clock.cardiacFraction(now));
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
  drawPhaseControls(clock, scene, now);

  if (ImGui::BeginCombo("transfer fn", presetNames_[preset_].c_str())) {
    for (int i = 0; i < static_cast<int>(presetNames_.size()); ++i) {
      if (ImGui::Selectable(presetNames_[i].c_str(), i == preset_) && i != preset_) {
        preset_ = i;
        scene.setTransferFunction(transferFunctionPreset(presetNames_[i]));
      }
    }
    ImGui::EndCombo();
  }
  drawRenderer(scene);
  drawMultiresolution(scene);
  drawStereo(stereo);
  bool crop = scene.cropToHeart();
  if (ImGui::Checkbox("crop to heart", &crop)) scene.setCropToHeart(crop);
  ImGui::SameLine();
  bool shading = scene.shading();
  if (ImGui::Checkbox("shading", &shading)) scene.setShading(shading);
  ImGui::SameLine();
  if (ImGui::Button("reset view")) scene.resetCamera();
  ImGui::TextDisabled("drag: rotate  right/wheel: zoom  middle: pan");
  ImGui::TextDisabled("space: pause  arrows: step  i: interpolation  m: renderer  q/Esc: quit");
  ImGui::End();
}

}  // namespace cardio
