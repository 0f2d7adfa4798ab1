#pragma once
// The workstation's views and how they share the window: 2x2 (axial, coronal, sagittal, 3D),
// 1x3 (the three MPR views in a column beside a large 3D view) or single (the 3D view alone),
// any view maximised by a double click (a double click again restores). The 3D view is the
// CardiacScene's renderer in its viewport; the MPR views are textures drawn by ImGui behind the
// panels. The linked crosshair, the window/level and the HU probe live here, and the mouse in an
// MPR view goes to the active MprTool first, then to the crosshair (left: click to move, drag a
// line to rotate), window/level (right-drag) and slice scrolling (wheel, PageUp/PageDown).
#include <imgui.h>

#include <array>
#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "LayoutState.h"
#include "MprTool.h"
#include "MprView.h"
#include "core/mpr/LinkedCrosshair.h"
#include "core/mpr/WindowLevel.h"

namespace cardio {

class CardiacScene;

// The HU probe's last reading: the value under the cursor in an MPR view.
struct ProbeReading {
  bool valid = false;
  std::string view;
  double hu = 0;
  bool inside = false;  // false: the cursor is outside the volume (the value is the padding)
  Vec3 world{};
  std::array<int, 3> voxel{};
  std::size_t phase = 0;
};

class Layout {
 public:
  // `layout`: "2x2", "1x3" or "single"; throws std::invalid_argument otherwise.
  Layout(CardiacScene& scene, const std::string& layout = "2x2");
  ~Layout();

  void addTool(MprTool* tool) { tools_.push_back(tool); }
  // The views' GL textures freed, before the window's context goes.
  void releaseTextures() {
    for (const auto& v : views_) v->releaseTexture();
  }
  LayoutState state() const;
  // Throws std::invalid_argument for an unknown layout, view, slab mode or a rotation that is not
  // one (the layout is unchanged then).
  void apply(const LayoutState& state);

  const std::string& layout() const { return layout_; }
  void setLayout(const std::string& layout);  // as the constructor
  const std::string& maximised() const { return maximised_; }
  void toggleMaximised(const std::string& view);
  // Stereo output takes the whole window for the 3D view (the eyes are composed window-wide).
  void setWholeWindow3d(bool whole) { wholeWindow3d_ = whole; }

  LinkedCrosshair& crosshair() { return crosshair_; }
  const LinkedCrosshair& crosshair() const { return crosshair_; }
  WindowLevel& windowLevel() { return windowLevel_; }
  const std::vector<std::unique_ptr<MprView>>& views() const { return views_; }
  MprView* view(const std::string& name) const;
  const ProbeReading& probe() const { return probe_; }
  // Smallest voxel spacing: one PageUp/PageDown or wheel step.
  double sliceStepMm() const { return sliceStep_; }

  // Mean time per frame the MPR views took so far (reslicing, windowing, overlays), in ms.
  double mprMsPerFrame() const { return mprFrames_ ? 1000 * mprSeconds_ / mprFrames_ : 0.0; }

  // Per frame, before the 3D render: the rectangles of a window of `width` x `height` pixels
  // and the 3D renderer's viewport.
  void arrange(int width, int height);
  ImVec2 rect3dMin() const { return rect3dMin_; }
  bool show3d() const { return rect3dMax_.x > rect3dMin_.x; }
  bool in3d(double x, double y) const;
  double height3d() const { return rect3dMax_.y - rect3dMin_.y; }
  // The cardiac time the views were last resliced for (the 3D view's).
  const CineTime& cineTime() const { return time_; }
  // Reslices what changed; returns how many views were resliced.
  int update(const CineTime& time);
  // Into ImGui's background draw list: the MPR images, overlays, tools and the status line.
  void draw();

  // The window's input (window pixels, y down); true when the layout took it.
  bool mouseDown(int button, int mods, double x, double y);
  void mouseUp(int button, double x, double y);
  void mouseMove(double x, double y);
  bool scroll(double x, double y, double dy, int mods);
  bool key(int key);  // PageUp/PageDown scroll the hovered view; 'r' resets the obliques

 private:
  enum class Drag { None, Tool, Move, Rotate, WindowLevel };
  MprView* viewAt(double x, double y) const;
  bool doubleClick(int button, double x, double y);
  // Whether screen point p lies on one of the other planes' crosshair lines in `view` (away
  // from the centre, where a click moves the crosshair).
  bool onCrosshairLine(const MprView& view, ImVec2 p) const;
  void updateProbe(double x, double y);
  void drawStatus(ImDrawList* drawList) const;

  CardiacScene& scene_;
  std::string layout_;
  std::string maximised_;
  bool wholeWindow3d_ = false;
  bool statusLine_ = false;  // a strip of its own at the bottom (else over the 3D view)
  LinkedCrosshair crosshair_;
  WindowLevel windowLevel_;
  std::vector<std::unique_ptr<MprView>> views_;
  std::vector<MprTool*> tools_;
  Vec3 fovCentre_{};
  double fovMm_ = 100;
  double sliceStep_ = 1;
  int width_ = 1, height_ = 1;
  ImVec2 rect3dMin_{0, 0}, rect3dMax_{0, 0};
  ProbeReading probe_;
  CineTime time_;
  double mprSeconds_ = 0;
  long mprFrames_ = 0;
  // The drag in progress.
  Drag drag_ = Drag::None;
  MprView* dragView_ = nullptr;
  MprTool* dragTool_ = nullptr;
  double dragX_ = 0, dragY_ = 0, dragWindow_ = 0, dragLevel_ = 0, dragAngle_ = 0;
  double cursorX_ = -1, cursorY_ = -1;
  // The last press, for double clicks.
  std::chrono::steady_clock::time_point lastPress_{};
  double lastPressX_ = -100, lastPressY_ = -100;
};

}  // namespace cardio
