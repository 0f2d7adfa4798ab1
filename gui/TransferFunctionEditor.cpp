#include "TransferFunctionEditor.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "io/PresetLibrary.h"
#include "io/export/TransferFunctionFile.h"
#include "render/CardiacScene.h"

namespace cardio {

namespace {

constexpr float kCurveWidth = 420, kCurveHeight = 150, kBarHeight = 20, kStopHeight = 10;
constexpr float kPickPx = 7;

ImU32 colourOf(const Rgb& c, float alpha = 1.0f) {
  return ImGui::ColorConvertFloat4ToU32(
      ImVec4(static_cast<float>(c[0]), static_cast<float>(c[1]), static_cast<float>(c[2]), alpha));
}

}  // namespace

TransferFunctionEditor::TransferFunctionEditor(const PhaseSeries& series)
    : series_(series),
      edit_(transferFunctionPreset("cardiac")),
      presets_(transferFunctionPresetNames()) {}

void TransferFunctionEditor::setHome(float left, float top, bool collapsed) {
  home_[0] = left;
  home_[1] = top;
  startCollapsed_ = collapsed;
}

void TransferFunctionEditor::say(const std::string& message, bool error) {
  message_ = message;
  messageIsError_ = error;
}

void TransferFunctionEditor::apply(CardiacScene& scene) {
  const auto begin = std::chrono::steady_clock::now();
  scene.setTransferFunction(edit_.transferFunction());
  lastApplyMs_ =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - begin).count();
}

float TransferFunctionEditor::xOf(double hu, ImVec2 p0, ImVec2 size) const {
  return p0.x + static_cast<float>((hu - range_[0]) / (range_[1] - range_[0])) * size.x;
}

double TransferFunctionEditor::huOf(float x, ImVec2 p0, ImVec2 size) const {
  return range_[0] + (x - p0.x) / size.x * (range_[1] - range_[0]);
}

void TransferFunctionEditor::drawHistogram(ImDrawList* dl, ImVec2 p0, ImVec2 size) const {
  // Per pixel column the voxels whose HU falls under it, on a log scale.
  const auto& counts = histogram_->counts();
  std::vector<double> column(static_cast<std::size_t>(size.x), 0.0);
  for (std::size_t x = 0; x < column.size(); ++x) {
    const double a = huOf(p0.x + x, p0, size), b = huOf(p0.x + x + 1, p0, size);
    const long lo = std::max(0L, static_cast<long>(std::floor(a - histogram_->huMin())));
    const long hi = std::min(static_cast<long>(counts.size()),
                             static_cast<long>(std::floor(b - histogram_->huMin())) + 1);
    for (long bin = lo; bin < hi; ++bin) column[x] += counts[static_cast<std::size_t>(bin)];
  }
  const double top = std::log1p(*std::max_element(column.begin(), column.end()));
  if (top <= 0) return;
  for (std::size_t x = 0; x < column.size(); ++x) {
    const float h = static_cast<float>(std::log1p(column[x]) / top) * size.y;
    if (h > 0)
      dl->AddRectFilled(ImVec2(p0.x + x, p0.y + size.y - h), ImVec2(p0.x + x + 1, p0.y + size.y),
                        IM_COL32(90, 90, 100, 255));
  }
}

void TransferFunctionEditor::drawCurve(CardiacScene& scene) {
  const ImVec2 size(kCurveWidth, kCurveHeight);
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  ImGui::InvisibleButton("##opacity", size,
                         ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight);
  const bool hovered = ImGui::IsItemHovered();
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(p0, ImVec2(p0.x + size.x, p0.y + size.y), IM_COL32(20, 22, 30, 255));
  drawHistogram(dl, p0, size);
  const auto& nodes = edit_.transferFunction().opacityNodes();
  auto screen = [&](const TransferFunction::Node& n) {
    return ImVec2(xOf(n.hu, p0, size), p0.y + size.y - static_cast<float>(n.value[0]) * size.y);
  };
  const ImVec2 mouse = ImGui::GetIO().MousePos;
  int near = -1;
  float best = kPickPx * kPickPx;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const ImVec2 p = screen(nodes[i]);
    const float d2 = (p.x - mouse.x) * (p.x - mouse.x) + (p.y - mouse.y) * (p.y - mouse.y);
    if (d2 < best) best = d2, near = static_cast<int>(i);
  }
  const double mouseHu = huOf(mouse.x, p0, size);
  const double mouseOpacity = std::clamp(1.0 - (mouse.y - p0.y) / size.y, 0.0, 1.0);
  if (hovered && ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left) && near < 0) {
    point_ = static_cast<int>(edit_.addOpacityPoint(std::round(mouseHu), mouseOpacity));
    apply(scene);
  } else if (hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Left) && near >= 0) {
    point_ = near;
    draggingPoint_ = true;
  } else if (hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Right) && near >= 0) {
    if (edit_.removeOpacityPoint(static_cast<std::size_t>(near))) apply(scene);
    point_ = -1;
  }
  if (draggingPoint_ && !ImGui::IsMouseDown(ImGuiMouseButton_Left)) draggingPoint_ = false;
  if (draggingPoint_ && point_ >= 0 && point_ < static_cast<int>(nodes.size())) {
    const ImVec2 delta = ImGui::GetIO().MouseDelta;
    if (delta.x != 0 || delta.y != 0) {
      edit_.moveOpacityPoint(static_cast<std::size_t>(point_), std::round(mouseHu), mouseOpacity);
      apply(scene);
    }
  }
  // The curve as the renderer sees it (clamped beyond the end points).
  dl->PushClipRect(p0, ImVec2(p0.x + size.x, p0.y + size.y), true);
  const TransferFunction& tf = edit_.transferFunction();
  auto curveY = [&](double hu) {
    return p0.y + size.y - static_cast<float>(tf.opacity(hu)) * size.y;
  };
  std::vector<ImVec2> line{ImVec2(p0.x, curveY(range_[0]))};
  for (const auto& n : nodes) line.push_back(screen(n));
  line.push_back(ImVec2(p0.x + size.x, curveY(range_[1])));
  dl->AddPolyline(line.data(), static_cast<int>(line.size()), IM_COL32(240, 240, 240, 255), 0,
                  1.5f);
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const ImVec2 p = screen(nodes[i]);
    dl->AddCircleFilled(p, static_cast<int>(i) == point_ ? 5.5f : 4.0f,
                        colourOf(tf.color(nodes[i].hu)));
    dl->AddCircle(
        p, static_cast<int>(i) == point_ ? 5.5f : 4.0f,
        static_cast<int>(i) == near ? IM_COL32(255, 220, 0, 255) : IM_COL32(255, 255, 255, 255));
  }
  dl->PopClipRect();
  if (hovered)
    ImGui::SetTooltip("%.0f HU, opacity %.3f%s", mouseHu, mouseOpacity,
                      near >= 0 ? "\nright click: remove" : "\ndouble click: add a point");
}

void TransferFunctionEditor::drawColorBar(CardiacScene& scene) {
  const ImVec2 size(kCurveWidth, kBarHeight + kStopHeight);
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  ImGui::InvisibleButton("##colours", size,
                         ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight);
  const bool hovered = ImGui::IsItemHovered();
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const TransferFunction& tf = edit_.transferFunction();
  for (float x = 0; x < size.x; x += 2)
    dl->AddRectFilled(ImVec2(p0.x + x, p0.y), ImVec2(p0.x + x + 2, p0.y + kBarHeight),
                      colourOf(tf.color(huOf(p0.x + x + 1, p0, size))));
  const auto& stops = tf.colorNodes();
  const ImVec2 mouse = ImGui::GetIO().MousePos;
  int near = -1;
  float best = kPickPx;
  for (std::size_t i = 0; i < stops.size(); ++i) {
    const float d = std::abs(xOf(stops[i].hu, p0, size) - mouse.x);
    if (d < best) best = d, near = static_cast<int>(i);
  }
  const double mouseHu = huOf(mouse.x, p0, size);
  if (hovered && ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left) && near < 0) {
    stop_ = static_cast<int>(edit_.addColorStop(std::round(mouseHu), tf.color(mouseHu)));
    apply(scene);
  } else if (hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Left) && near >= 0) {
    stop_ = near;
    draggingStop_ = true;
  } else if (hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Right) && near >= 0) {
    if (edit_.removeColorStop(static_cast<std::size_t>(near))) apply(scene);
    stop_ = -1;
  }
  if (draggingStop_ && !ImGui::IsMouseDown(ImGuiMouseButton_Left)) draggingStop_ = false;
  if (draggingStop_ && stop_ >= 0 && ImGui::GetIO().MouseDelta.x != 0) {
    edit_.moveColorStop(static_cast<std::size_t>(stop_), std::round(mouseHu));
    apply(scene);
  }
  dl->PushClipRect(p0, ImVec2(p0.x + size.x, p0.y + size.y), true);
  const auto& now = edit_.transferFunction().colorNodes();
  for (std::size_t i = 0; i < now.size(); ++i) {
    const float x = xOf(now[i].hu, p0, size), y = p0.y + kBarHeight;
    const ImU32 edge =
        static_cast<int>(i) == stop_ ? IM_COL32(255, 220, 0, 255) : IM_COL32(230, 230, 230, 255);
    dl->AddTriangleFilled(ImVec2(x, y), ImVec2(x - 5, y + kStopHeight),
                          ImVec2(x + 5, y + kStopHeight),
                          colourOf({now[i].value[0], now[i].value[1], now[i].value[2]}));
    dl->AddTriangle(ImVec2(x, y), ImVec2(x - 5, y + kStopHeight), ImVec2(x + 5, y + kStopHeight),
                    edge);
  }
  dl->PopClipRect();
  if (stop_ >= 0 && stop_ < static_cast<int>(now.size())) {
    const auto& v = now[static_cast<std::size_t>(stop_)].value;
    float rgb[3] = {static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2])};
    ImGui::Text("stop at %.0f HU", now[static_cast<std::size_t>(stop_)].hu);
    ImGui::SameLine();
    if (ImGui::ColorEdit3("##stop", rgb, ImGuiColorEditFlags_NoInputs)) {
      edit_.recolorStop(static_cast<std::size_t>(stop_), {rgb[0], rgb[1], rgb[2]});
      apply(scene);
    }
  }
}

void TransferFunctionEditor::drawPresets(CardiacScene& scene) {
  ImGui::SetNextItemWidth(140);
  if (ImGui::BeginCombo("preset##tfedit", "load a preset")) {
    for (const std::string& name : presets_)
      if (ImGui::Selectable(name.c_str())) {
        edit_ = TransferFunctionEdit(transferFunctionPreset(name));
        point_ = stop_ = -1;
        apply(scene);
        say("preset " + name, false);
      }
    ImGui::EndCombo();
  }
  ImGui::SameLine();
  ImGui::SetNextItemWidth(160);
  ImGui::DragFloatRange2("HU shown", &range_[0], &range_[1], 5.0f, -1024.0f, 3071.0f, "%.0f",
                         "%.0f");
  if (range_[1] < range_[0] + 50) range_[1] = range_[0] + 50;
}

void TransferFunctionEditor::drawFiles(CardiacScene& scene) {
  ImGui::SetNextItemWidth(260);
  ImGui::InputText("##tfpath", path_, sizeof path_);
  ImGui::SameLine();
  if (ImGui::Button("load")) {
    try {
      edit_ = TransferFunctionEdit(TransferFunctionFile::load(path_));
      point_ = stop_ = -1;
      apply(scene);
      say(std::string("loaded ") + path_, false);
    } catch (const std::exception& e) {
      say(e.what(), true);
    }
  }
  ImGui::SameLine();
  if (ImGui::Button("save")) {
    try {
      TransferFunctionFile::save(path_, edit_.transferFunction(), "edited in cardio4d view");
      say(std::string("saved ") + path_, false);
    } catch (const std::exception& e) {
      say(e.what(), true);
    }
  }
  if (!message_.empty()) {
    ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + kCurveWidth);
    if (messageIsError_)
      ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.35f, 1.0f), "%s", message_.c_str());
    else
      ImGui::TextDisabled("%s", message_.c_str());
    ImGui::PopTextWrapPos();
  }
}

void TransferFunctionEditor::draw(CardiacScene& scene) {
  // Changed elsewhere (the main panel's preset): edit that one.
  if (!(scene.transferFunction() == edit_.transferFunction())) {
    edit_ = TransferFunctionEdit(scene.transferFunction());
    point_ = stop_ = -1;
    draggingPoint_ = draggingStop_ = false;
  }
  ImGui::SetNextWindowPos(ImVec2(home_[0], home_[1]), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowCollapsed(startCollapsed_, ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("transfer function", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::End();
    return;
  }
  if (!histogram_) histogram_.emplace(series_, 4096, -1024, 3072);
  drawPresets(scene);
  drawCurve(scene);
  drawColorBar(scene);
  ImGui::TextDisabled("%zu opacity points, %zu colour stops; last change %.2f ms to apply",
                      edit_.transferFunction().opacityNodes().size(),
                      edit_.transferFunction().colorNodes().size(), lastApplyMs_);
  drawFiles(scene);
  ImGui::End();
}

}  // namespace cardio
