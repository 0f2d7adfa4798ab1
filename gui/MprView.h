#pragma once
// One MPR view of the workstation (axial, coronal or sagittal, tilted by the linked crosshair):
// its rectangle in the window, its plane through the 4D series at the cardiac time the 3D view
// shows (core/mpr/Reslicer, both cores, the bracketing phases blended), the windowed image as a GL
// texture drawn by ImGui, and its overlay: orientation letters, a scale bar in mm and the other
// two planes' crosshair lines. It reslices only when the plane, the cardiac time, the slab or the
// size changed, and re-windows only when the window/level changed.
#include <imgui.h>

#include <cstddef>
#include <string>
#include <vector>

#include "core/mpr/LinkedCrosshair.h"
#include "core/PhaseSeries.h"
#include "core/mpr/ReslicePlane.h"
#include "core/mpr/SlabMode.h"
#include "core/mpr/SliceImage.h"
#include "core/mpr/WindowLevel.h"

namespace cardio {

// Where the cine is: the cardiac time and whether the bracketing phases are blended.
struct CineTime {
  double fraction = 0;      // of R-R
  bool interpolate = true;  // false: phase `phase` as such
  std::size_t phase = 0;
};

class MprView {
 public:
  // The image is resliced at the view's size, at most `maxSide` pixels along its longer side.
  MprView(std::string name, ImU32 colour, int maxSide = 512);
  ~MprView();
  MprView(const MprView&) = delete;
  MprView& operator=(const MprView&) = delete;

  const std::string& name() const { return name_; }
  ImU32 colour() const { return colour_; }
  const ReslicePlane& plane() const { return plane_; }    // the plane shown now, world LPS mm
  const SliceImage& hu() const { return hu_; }            // the HU image shown now
  std::size_t shownPhase() const { return shownPhase_; }  // nearest phase when interpolated
  ImVec2 worldToScreen(const Vec3& world) const;  // ImGui screen coordinates (pixels, y down)
  Vec3 screenToWorld(ImVec2 screen) const;        // on the plane
  bool contains(ImVec2 screen) const;             // inside this view's rectangle
  double pixelsPerMm() const;                     // screen pixels per mm at the current zoom
  ImVec2 rectMin() const { return min_; }
  ImVec2 rectMax() const { return max_; }

  void setRect(ImVec2 min, ImVec2 max) { min_ = min, max_ = max; }
  double slabMm() const { return slabMm_; }
  SlabMode slabMode() const { return mode_; }
  // Throws std::invalid_argument for a negative or non-finite thickness.
  void setSlab(double mm, SlabMode mode);
  double zoom() const { return zoom_; }
  void setZoom(double zoom);  // clamped to [0.25, 16]
  // Reslices if anything changed. The field of view is `fovMm` wide (at zoom 1) across the
  // view's shorter side, centred on `fovCentre` moved onto the plane. Returns whether it did.
  bool update(const LinkedCrosshair& crosshair, const PhaseSeries& series, const Vec3& fovCentre,
              double fovMm, const CineTime& time);
  // The image, windowed, and the overlay, into `drawList` (clipped to the rectangle).
  void draw(ImDrawList* drawList, const WindowLevel& wl, const LinkedCrosshair& crosshair,
            const std::vector<const MprView*>& others);
  // The image pixel (column, row from the bottom) under `screen`, unclamped.
  void imagePixel(ImVec2 screen, double& x, double& y) const;

  double lastResliceMs() const { return lastResliceMs_; }
  // Frees the GL texture (while the window's context is current; the next draw makes a new one).
  void releaseTexture();

 private:
  void upload(const WindowLevel& wl);
  void drawOverlay(ImDrawList* drawList, const LinkedCrosshair& crosshair,
                   const std::vector<const MprView*>& others) const;
  void drawScaleBar(ImDrawList* drawList) const;

  std::string name_;
  ImU32 colour_;
  int maxSide_;
  ImVec2 min_{0, 0}, max_{1, 1};
  double slabMm_ = 0;
  SlabMode mode_ = SlabMode::Thin;
  double zoom_ = 1;
  ReslicePlane plane_;
  SliceImage hu_;
  std::size_t shownPhase_ = 0;
  // What hu_ was resliced for, and what the texture was windowed with.
  std::string key_;
  bool textureStale_ = true;
  WindowLevel uploaded_;
  unsigned texture_ = 0;
  double lastResliceMs_ = 0;
};

}  // namespace cardio
