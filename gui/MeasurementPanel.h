#pragma once
// The measurements' ImGui panel (docs/MEASUREMENTS.md): the tool (none, distance, angle,
// ellipse, polygon, point with its text), whether a new measurement belongs to the phase shown
// or to all phases, and the list with each one's value; select, edit the selected one's text,
// delete, undo, redo. ROI statistics are core's roiHuStatistics, the numbers `report` prints:
// a thin plane on the voxel grid through the ROI's own phase (an all-phases ROI: the phase the
// views show, the nearest one while they interpolate in time), never the image on screen (a
// slab, a blend of two phases, zoomed pixels). They follow the timeline: recomputed when the
// measurement or that phase changes.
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

  // The value shown on the views: "23.4 mm", "47.1°", "mean 412.3 ± 15.1 HU, 78.5 mm²" (the
  // ROI's own area, roiAreaMm2; area only until the statistics are known), the point's text.
  std::string label(const Measurement& m) const;
  // An ROI's line in the list and the summary: roiStatisticsText, as the report's cell.
  std::string roiText(const Measurement& m) const;
  // The ROI statistics shown for measurement `id`, nullptr when none (not an ROI, no image yet).
  const RoiStatistics* statistics(int id) const;
  // One line per measurement: "measurement: #1 distance 23.4 mm, all phases, view axial";
  // an ROI's value is roiText.
  void printSummary(std::ostream& out) const;

 private:
  struct Entry {
    RoiStatistics stats;
    std::size_t phase = 0;       // the phase they were taken at
    std::uint64_t revision = 0;  // the set's when they were taken
    bool computed = false;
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
