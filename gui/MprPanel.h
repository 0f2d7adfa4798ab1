#pragma once
// The MPR views' ImGui panel: the layout (2x2, 1x3, single), window/level with its presets
// (data/presets/window-level and the user's, through PresetLibrary), each view's slab thickness
// and mode (thin, MIP, MinIP, mean) and zoom, the plane outlines in the 3D view, the reset of
// the oblique planes, the crosshair and the time each view took to reslice.
#include <string>
#include <vector>

namespace cardio {

class Layout;
class PlaneOutlines;

class MprPanel {
 public:
  MprPanel();
  // Where the panel first opens (its top-left corner, window pixels) and whether collapsed.
  void setHome(float left, float top, bool collapsed);
  void draw(Layout& layout, PlaneOutlines& outlines);

 private:
  void drawWindowLevel(Layout& layout);
  void drawViews(Layout& layout);

  std::vector<std::string> presets_;
  float home_[2] = {12, 40};
  bool startCollapsed_ = true;
};

}  // namespace cardio
