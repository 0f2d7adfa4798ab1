#include "EcgPanel.h"

#include <imgui.h>

#include <algorithm>

#include "ecg/LiveGating.h"
#include "render/GatedDisplay.h"

namespace cardio {
namespace {

constexpr float kStripWidth = 420, kEcgHeight = 90, kPhaseHeight = 36;
constexpr double kStripSpanS = 5;
constexpr double kMvRange[2] = {-1.0, 2.0};  // the chart's vertical span, mV

const ImU32 kTrace = IM_COL32(220, 220, 220, 255), kRMark = IM_COL32(255, 70, 70, 255),
            kGated = IM_COL32(80, 220, 120, 255), kFree = IM_COL32(255, 170, 60, 255),
            kFrame = IM_COL32(90, 90, 90, 255);

}  // namespace

void EcgPanel::drawStrip(const LiveGating& gating, double nowS) {
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const float top = origin.y, phaseTop = top + kEcgHeight + 4, bottom = phaseTop + kPhaseHeight;
  const auto x = [&](double t) {
    return origin.x + static_cast<float>((t - (nowS - kStripSpanS)) / kStripSpanS) * kStripWidth;
  };
  const auto mvY = [&](double mv) {
    const double f = std::clamp((mv - kMvRange[0]) / (kMvRange[1] - kMvRange[0]), 0.0, 1.0);
    return top + kEcgHeight * static_cast<float>(1 - f);
  };
  draw->AddRect(origin, ImVec2(origin.x + kStripWidth, top + kEcgHeight), kFrame);
  draw->AddRect(ImVec2(origin.x, phaseTop), ImVec2(origin.x + kStripWidth, bottom), kFrame);
  // One point per pixel column: the samples arrive at hundreds per second.
  ImVec2 previous(-1, 0);
  for (const StripPoint& s : gating.samples()) {
    const ImVec2 p(x(s.timeS), mvY(s.value));
    if (p.x < origin.x) continue;
    if (previous.x >= 0 && p.x - previous.x < 1 && std::abs(p.y - previous.y) < 1) continue;
    if (previous.x >= 0) draw->AddLine(previous, p, kTrace);
    previous = p;
  }
  for (const double r : gating.rTimes())
    if (x(r) >= origin.x) draw->AddLine(ImVec2(x(r), top), ImVec2(x(r), top + 12), kRMark, 2);
  // The displayed phase: the R-R share each frame showed, 0 at the bottom, 1 at the top; frames
  // joined within a cycle.
  const StripPoint* before = nullptr;
  for (const StripPoint& f : gating.shown()) {
    const float px = x(f.timeS);
    if (px < origin.x || px > origin.x + kStripWidth) continue;
    const ImVec2 p(px, bottom - kPhaseHeight * static_cast<float>(f.value));
    const ImU32 colour = f.gated ? kGated : kFree;
    draw->AddCircleFilled(p, 1.5f, colour);
    if (before && f.value >= before->value)
      draw->AddLine(
          ImVec2(x(before->timeS), bottom - kPhaseHeight * static_cast<float>(before->value)), p,
          colour);
    before = &f;
  }
  ImGui::Dummy(ImVec2(kStripWidth, bottom - top + 2));
  ImGui::TextDisabled("last %.0f s: ECG, R marks (red); shown R-R share (green gated, orange free)",
                      kStripSpanS);
}

void EcgPanel::draw(const LiveGating& gating, const GatedDisplay& display, double nowS,
                    bool paused) {
  // Bottom left, under the main panel.
  ImGui::SetNextWindowPos(ImVec2(12, ImGui::GetIO().DisplaySize.y - 12), ImGuiCond_FirstUseEver,
                          ImVec2(0, 1));
  ImGui::Begin("ECG gating", nullptr, ImGuiWindowFlags_AlwaysAutoResize);
  const LiveGatingOptions& o = gating.options();
  const EcgSource& source = gating.source();
  ImGui::Text("source   %s  [%s]", source.name().c_str(), toString(source.state()));
  ImGui::Text("gating   %s, detector %s, %zu phases%s",
              o.clock.mode == GatingMode::Delayed ? "delayed" : "predictive", o.detector.c_str(),
              o.clock.phases, o.clock.interpolation ? ", blended" : "");
  ImGui::Text("HR       %5.1f bpm  (R-R %.0f ms, %zu beats)", gating.heartRateBpm(),
              1000 * gating.intervalS(), gating.beats());
  if (paused)
    ImGui::TextColored(ImVec4(1.0f, 0.7f, 0.3f, 1.0f), "paused: the gating resumes on play");
  else if (gating.gated())
    ImGui::TextColored(ImVec4(0.3f, 0.9f, 0.5f, 1.0f), "GATED to the ECG");
  else
    ImGui::TextColored(ImVec4(1.0f, 0.65f, 0.25f, 1.0f), "FREE-RUNNING cine at %.0f bpm: %s",
                       gating.heartRateBpm(), gating.freeRunReason().c_str());
  ImGui::Text(
      "latency  %5.1f ms (render %.1f ms), step %.2f voxels at %.0f %% resolution, "
      "budget %.1f ms",
      1000 * display.latencyS(), 1000 * display.renderS(), display.setting().step,
      100 * display.setting().resolution,
      1000 * gating.phaseBudgetS() / GatedDisplay::kFramesPerPhase);
  ImGui::Text("frames   %zu gated, %zu free; fell back %zu, resumed %zu", gating.framesGated(),
              gating.framesFree(), gating.fallbacks(), gating.resumes());
  drawStrip(gating, nowS);
  ImGui::End();
}

}  // namespace cardio
