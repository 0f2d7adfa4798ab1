#pragma once
// What a tool on the MPR views implements (a measurement, a seed picker): the layout gives the
// mouse events in an MPR view to the active tools first, before its crosshair and window/level
// handling, and lets every tool draw on every view each frame.
#include <imgui.h>

namespace cardio {

class MprView;

class MprTool {
 public:
  virtual ~MprTool() = default;
  virtual bool active() const = 0;  // false: the layout handles the mouse as usual
  // true when the tool took the event
  virtual bool mouseDown(MprView& view, ImVec2 screen, int button, int mods) = 0;
  virtual void mouseMove(MprView& view, ImVec2 screen) = 0;
  virtual void mouseUp(MprView& view, ImVec2 screen, int button) = 0;
  virtual void draw(const MprView& view,
                    ImDrawList* drawList) const = 0;  // every frame, every view
};

}  // namespace cardio
