#include "MeasurementPanel.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "Layout.h"
#include "core/TextFormat.h"

namespace cardio {
MeasurementPanel::MeasurementPanel(MeasurementSet& set, MeasurementTool& tool)
    : set_(set), tool_(tool) {}

void MeasurementPanel::setHome(float left, float top, bool collapsed) {
  home_[0] = left;
  home_[1] = top;
  startCollapsed_ = collapsed;
}

void MeasurementPanel::update(const Layout& layout, const PhaseSeries& series) {
  for (auto it = stats_.begin(); it != stats_.end();)  // forget removed ones
    it = set_.find(it->first) ? std::next(it) : stats_.erase(it);
  for (const Measurement& m : set_.all())
    if (isRoi(m.kind)) updateRoi(m, layout, series);
}

void MeasurementPanel::updateRoi(const Measurement& m, const Layout& layout,
                                 const PhaseSeries& series) {
  const MprView* view = layout.view(m.view);
  if (!view && !layout.views().empty()) view = layout.views().front().get();
  const std::size_t phase = roiPhase(m, view ? view->shownPhase() : 0);
  Entry& e = stats_[m.id];
  if (e.computed && e.revision == set_.revision() && e.phase == phase) return;
  e.stats =
      phase < series.size() ? roiHuStatistics(m, series.phase(phase).volume) : RoiStatistics{};
  e.phase = phase;
  e.revision = set_.revision();
  e.computed = true;
}

const RoiStatistics* MeasurementPanel::statistics(int id) const {
  const auto it = stats_.find(id);
  return it == stats_.end() ? nullptr : &it->second.stats;
}

std::string MeasurementPanel::label(const Measurement& m) const {
  switch (m.kind) {
    case MeasurementKind::Distance:
      return formatNumbers("%.1f mm", distanceMm(m));
    case MeasurementKind::Angle:
      return formatNumbers("%.1f\xc2\xb0", angleDegrees(m));
    case MeasurementKind::Point:
      return m.text;
    case MeasurementKind::Ellipse:
    case MeasurementKind::Polygon: {
      const RoiStatistics* s = m.id ? statistics(m.id) : nullptr;
      if (!s || !s->pixels) return formatNumbers("%.1f mm\xc2\xb2", roiAreaMm2(m));
      return formatNumbers("mean %.1f \xc2\xb1 %.1f HU, %.1f mm\xc2\xb2", s->meanHu, s->sdHu,
                           roiAreaMm2(m));
    }
  }
  return "";
}

std::string MeasurementPanel::roiText(const Measurement& m) const {
  const auto it = stats_.find(m.id);
  if (it == stats_.end()) return formatNumbers("area %.1f mm\xc2\xb2", roiAreaMm2(m));
  return roiStatisticsText(m, it->second.stats, it->second.phase);
}

void MeasurementPanel::printSummary(std::ostream& out) const {
  for (const Measurement& m : set_.all()) {
    out << "measurement: #" << m.id << " " << measurementKindName(m.kind) << " ";
    if (isRoi(m.kind)) {
      out << roiText(m);
    } else if (m.kind == MeasurementKind::Distance) {
      out << distanceMm(m) << " mm";
    } else if (m.kind == MeasurementKind::Angle) {
      out << angleDegrees(m) << " degrees";
    } else {
      out << "\"" << m.text << "\"";
    }
    out << ", " << (m.phase ? "phase " + std::to_string(*m.phase) : std::string("all phases"))
        << ", view " << (m.view.empty() ? "-" : m.view) << "\n";
  }
}

bool MeasurementPanel::key(int key, int mods) {
  using Mode = MeasurementTool::Mode;
  if (mods & GLFW_MOD_CONTROL) {
    if (key == GLFW_KEY_Z && (mods & GLFW_MOD_SHIFT)) return set_.redo(), true;
    if (key == GLFW_KEY_Z) return set_.undo(), true;
    if (key == GLFW_KEY_Y) return set_.redo(), true;
    return false;
  }
  if (key == GLFW_KEY_DELETE || key == GLFW_KEY_BACKSPACE) {
    if (!set_.find(tool_.selected())) return false;
    set_.remove(tool_.selected());
    return true;
  }
  const std::map<int, Mode> tools{{GLFW_KEY_D, Mode::Distance}, {GLFW_KEY_A, Mode::Angle},
                                  {GLFW_KEY_E, Mode::Ellipse},  {GLFW_KEY_P, Mode::Polygon},
                                  {GLFW_KEY_T, Mode::Point},    {GLFW_KEY_N, Mode::None}};
  const auto it = tools.find(key);
  if (it == tools.end()) return false;
  tool_.setMode(it->second);
  return true;
}

void MeasurementPanel::draw() {
  using Mode = MeasurementTool::Mode;
  ImGui::SetNextWindowPos(ImVec2(home_[0], home_[1]), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowCollapsed(startCollapsed_, ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Measurements", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::End();
    return;
  }
  int mode = static_cast<int>(tool_.mode());
  const Mode modes[] = {Mode::None,    Mode::Distance, Mode::Angle,
                        Mode::Ellipse, Mode::Polygon,  Mode::Point};
  for (Mode m : modes) {
    if (m != Mode::None) ImGui::SameLine();
    if (ImGui::RadioButton(MeasurementTool::modeName(m), &mode, static_cast<int>(m)))
      tool_.setMode(m);
  }
  int all = tool_.allPhases() ? 1 : 0;
  ImGui::TextUnformatted("new ones on:");
  ImGui::SameLine();
  if (ImGui::RadioButton("all phases", &all, 1)) tool_.setAllPhases(true);
  ImGui::SameLine();
  if (ImGui::RadioButton("this phase", &all, 0)) tool_.setAllPhases(false);
  std::strncpy(text_, tool_.pointText().c_str(), sizeof text_ - 1);
  if (ImGui::InputText("point text", text_, sizeof text_)) tool_.pointText() = text_;
  if (!tool_.problem().empty())
    ImGui::TextColored(ImVec4(1, 0.4f, 0.3f, 1), "%s", tool_.problem().c_str());
  ImGui::BeginDisabled(!set_.canUndo());
  if (ImGui::Button("undo (ctrl+z)")) set_.undo();
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(!set_.canRedo());
  if (ImGui::Button("redo (ctrl+y)")) set_.redo();
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(!set_.find(tool_.selected()));
  if (ImGui::Button("delete")) set_.remove(tool_.selected());
  ImGui::EndDisabled();
  drawSelected();
  drawList();
  ImGui::End();
}

void MeasurementPanel::drawSelected() {
  const Measurement* selected = set_.find(tool_.selected());
  if (!selected) return;
  if (editing_ != selected->id) {  // a new selection: edit its text
    editing_ = selected->id;
    std::strncpy(edit_, selected->text.c_str(), sizeof edit_ - 1);
  }
  ImGui::InputText("text of the selected", edit_, sizeof edit_);
  ImGui::SameLine();
  if (ImGui::Button("set") && selected->text != edit_) {
    Measurement changed = *selected;
    changed.text = edit_;
    set_.update(changed);  // one undo step
  }
}

void MeasurementPanel::drawList() {
  for (const Measurement& m : set_.all()) {
    std::string value;
    try {
      value = isRoi(m.kind) ? roiText(m) : label(m);
    } catch (const std::invalid_argument& e) {
      value = e.what();
    }
    const std::string row = "#" + std::to_string(m.id) + " " + measurementKindName(m.kind) + " " +
                            value + "  [" +
                            (m.phase ? "phase " + std::to_string(*m.phase) : "all phases") +
                            (m.view.empty() ? "" : ", " + m.view) + "]";
    if (ImGui::Selectable(row.c_str(), m.id == tool_.selected())) tool_.setSelected(m.id);
  }
}

}  // namespace cardio
