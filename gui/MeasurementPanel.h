#pragma once
// The measurements' ImGui panel (docs/MEASUREMENTS.md): the tool (none, distance, angle,
// ellipse, polygon, point with its text), whether a new measurement belongs to the phase shown
// or to all phases, and the list with each one's value; select, edit the selected one's text,
// delete, undo, redo. ROI
// statistics follow the timeline: each frame they are taken from the HU image its view shows
// now (the phase or cardiac time shown, its slab); when that view's plane does not hold the ROI
// (scrolled or tilted away), or the ROI belongs to another phase than the one shown, from a thin
// plane through the ROI resliced from the ROI's phase (or the phase shown), cached until the
// measurement or the phase changes.
#include <cstdint>
#include <map>
#include <ostream>
#include <string>

#include "MeasurementTool.h"
#include "core/PhaseSeries.h"
#include "core/analysis/RoiStatistics.h"

namespace cardio {

class Layout;

class MeasurementPanel {
 public:
  MeasurementPanel(MeasurementSet& set, MeasurementTool& tool);
  void setHome(float left, float top, bool collapsed);

  // Per frame, after the views are resliced.
  void update(const Layout& layout, const PhaseSeries& series);
  void draw();
  // Ctrl+Z undo, Ctrl+Y or Ctrl+Shift+Z redo, Delete/Backspace the selected one, and the tools:
  // d distance, a angle, e ellipse, p polygon, t point, n none. GLFW key codes; true if taken.
  bool key(int key, int mods);

  // The value shown on the views and in the list: "23.4 mm", "47.1°", "mean 412.3 ± 15.1 HU,
  // 78.5 mm²" (the ROI's own area, roiAreaMm2; area only until the statistics are known), the
  // point's text.
  std::string label(const Measurement& m) const;
  // The ROI statistics shown for measurement `id`, nullptr when none (not an ROI, no image yet).
  const RoiStatistics* statistics(int id) const;
  // One line per measurement: "measurement: #1 distance 23.4 mm, all phases, view axial".
  void printSummary(std::ostream& out) const;

 private:
  struct Entry {
    RoiStatistics stats;
    std::size_t phase = 0;
    bool fromView = false;
    std::uint64_t revision = 0;  // the set's, for the resliced ones
  };
  void updateRoi(const Measurement& m, const Layout& layout, const PhaseSeries& series);
  void drawList();
  void drawSelected();  // the selected one's text, editable

  MeasurementSet& set_;
  MeasurementTool& tool_;
  std::map<int, Entry> stats_;
  float home_[2] = {12, 68};
  bool startCollapsed_ = true;
  char text_[128] = "note";
  int editing_ = 0;  // the measurement whose text edit_ holds
  char edit_[128] = "";
};

}  // namespace cardio
