#pragma once
// The transfer-function editor: the study's HU histogram (log counts, computed once) behind the
// opacity curve (computed when the panel is first opened), whose points drag (double click adds
// one, right click removes one), a colour bar whose stops drag the same way and recolour
// (ImGui::ColorEdit3 on the selected stop), a preset picker, and load / save as the JSON of
// data/presets (a path field). Every change goes to the scene at once
// (CardiacScene::setTransferFunction: the renderer rebuilds its transfer tables at the next frame,
// no volume is uploaded), so the heart beats on while it is edited. A change made elsewhere (the
// main panel's preset) is picked up.
#include <imgui.h>

#include <optional>
#include <string>
#include <vector>

#include "core/analysis/HuHistogram.h"
#include "core/raycast/TransferFunctionEdit.h"

namespace cardio {

class CardiacScene;

class TransferFunctionEditor {
 public:
  explicit TransferFunctionEditor(const PhaseSeries& series);
  void setHome(float left, float top, bool collapsed);
  void draw(CardiacScene& scene);

 private:
  void apply(CardiacScene& scene);
  void drawPresets(CardiacScene& scene);
  void drawCurve(CardiacScene& scene);
  void drawColorBar(CardiacScene& scene);
  void drawFiles(CardiacScene& scene);
  void drawHistogram(ImDrawList* drawList, ImVec2 p0, ImVec2 size) const;
  float xOf(double hu, ImVec2 p0, ImVec2 size) const;
  double huOf(float x, ImVec2 p0, ImVec2 size) const;
  void say(const std::string& message, bool error);

  const PhaseSeries& series_;
  // 1 HU bins over the renderer's -1024..3071 HU, computed when the panel is first opened (a
  // pass over every voxel of every phase: about a second for ten 512 x 512 x 256 phases).
  std::optional<HuHistogram> histogram_;
  TransferFunctionEdit edit_;
  std::vector<std::string> presets_;
  float range_[2] = {-300.0f, 1200.0f};  // the HU shown across the curve
  int point_ = -1, stop_ = -1;           // selected opacity point and colour stop
  bool draggingPoint_ = false, draggingStop_ = false;
  char path_[512] = "transfer-function.json";
  std::string message_;
  bool messageIsError_ = false;
  double lastApplyMs_ = 0;
  float home_[2] = {12, 100};
  bool startCollapsed_ = true;
};

}  // namespace cardio
