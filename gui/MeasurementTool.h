#pragma once
// The measurement tools on the MPR views (docs/MEASUREMENTS.md): with a tool chosen, the left
// button makes measurements in world coordinates (MprView::screenToWorld) instead of moving the
// crosshair:
//   distance  drag from one end to the other
//   angle     three clicks: the end of one arm, the vertex, the end of the other arm
//   ellipse   drag from the centre to a corner of its bounding box (axes along the view's)
//   polygon   click the vertices; click the first again (or right-click) to close it
//   point     click: a point with the panel's text
// and, on any tool, dragging a handle of a measurement shown in the view moves that point (one
// undo step). Every measurement visible at the view's phase is drawn on every view whose plane
// it lies in (within half a slice: half the larger of the slice step and the slab), with its
// value as the label (the panel gives the ROI statistics).
#include <functional>
#include <string>
#include <vector>

#include "MprTool.h"
#include "core/workspace/MeasurementSet.h"

namespace cardio {

class MeasurementTool : public MprTool {
 public:
  enum class Mode { None, Distance, Angle, Ellipse, Polygon, Point };
  using Label = std::function<std::string(const Measurement&)>;

  MeasurementTool(MeasurementSet& set, Label label);

  Mode mode() const { return mode_; }
  void setMode(Mode mode);  // drops a measurement in progress
  bool allPhases() const { return allPhases_; }
  void setAllPhases(bool all) { allPhases_ = all; }
  std::string& pointText() { return pointText_; }  // the next point annotation's text
  void setSliceMm(double mm) { sliceMm_ = mm; }
  int selected() const { return selected_; }
  void setSelected(int id) { selected_ = id; }
  // The last refused measurement's reason ("" after a good one).
  const std::string& problem() const { return problem_; }
  static const char* modeName(Mode mode);  // "none", "distance", ...

  // Whether `m` lies in `view`'s plane, within half a slice.
  bool onView(const Measurement& m, const MprView& view) const;

  bool active() const override { return mode_ != Mode::None; }
  bool mouseDown(MprView& view, ImVec2 screen, int button, int mods) override;
  void mouseMove(MprView& view, ImVec2 screen) override;
  void mouseUp(MprView& view, ImVec2 screen, int button) override;
  void draw(const MprView& view, ImDrawList* drawList) const override;

 private:
  struct Grab {  // a handle being dragged
    int id = 0;
    std::size_t point = 0;
    Measurement moved;
  };
  bool grab(const MprView& view, ImVec2 screen);
  void moveGrabbed(const MprView& view, ImVec2 screen);
  void click(MprView& view, const Vec3& world, ImVec2 screen);
  // The pending points of a drag tool as a measurement (distance, ellipse).
  std::vector<Vec3> dragShape(const MprView& view) const;
  void finish(const MprView& view, MeasurementKind kind, std::vector<Vec3> points);
  void drawMeasurement(const MprView& view, ImDrawList* drawList, const Measurement& m,
                       unsigned colour) const;

  MeasurementSet& set_;
  Label label_;
  Mode mode_ = Mode::None;
  bool allPhases_ = true;
  std::string pointText_ = "note";
  double sliceMm_ = 1;
  int selected_ = 0;
  std::string problem_;
  // In progress: the view it is made in, its points so far and the cursor.
  std::string pendingView_;
  std::vector<Vec3> pending_;
  Vec3 cursor_{};
  bool dragging_ = false;
  bool grabbing_ = false;
  Grab grab_;
};

}  // namespace cardio
