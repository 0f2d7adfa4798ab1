#pragma once
// The VOI of dynamic multiresolution (paper 3.4) as a box widget over the 3D view (issue 10):
// its 12 edges and 7 handles (a face handle at each face's centre, one at the box's centre)
// drawn with ImGui's background draw list, projected through the renderer's camera (the same
// world -> display transform as vtkRenderer::WorldToDisplay). A left-button press on a handle
// takes the mouse before the camera control: dragging a face handle moves that face along its
// normal, dragging the centre handle (or any handle with Shift) moves the whole box; the box
// stays inside the volume with sides of at least two voxels (core/raycast/VoiBox). Every move goes
// to CardiacScene::setMultiresolution at once, keeping n and the adjustment (uniforms only, nothing
// rebuilt, so it works while the heart beats); the panel's sliders read the box back. Shown only
// while the scene has a VOI, with a mapper that has multiresolution, and in mono.
#include "core/raycast/VoiBox.h"

namespace cardio {

class CardiacScene;

class VoiBoxWidget {
 public:
  // Whether the widget is shown for the scene now.
  static bool shown(const CardiacScene& scene, bool mono);
  // The scene's VOI (the scene must have one), or the box [low, high], as a widget box inside
  // the volume's world box with sides of at least two voxels.
  static VoiBox boxOf(const CardiacScene& scene);
  static VoiBox boxOf(const CardiacScene& scene, const Vec3& low, const Vec3& high);
  // Draws the box over the scene's viewport; call inside an ImGui frame. `width` x `height`:
  // the window in ImGui's (and the cursor's) pixels.
  void draw(const CardiacScene& scene, bool mono, int width, int height) const;
  // A left-button press at the cursor (x, y); true when it was on a handle (the widget drags).
  bool press(const CardiacScene& scene, bool mono, double x, double y, bool shift, int width,
             int height);
  // The cursor moved while the widget drags: moves the face or the box, applies it to `scene`.
  void moveTo(CardiacScene& scene, double x, double y, int width, int height);
  void release() { handle_ = -1; }
  bool dragging() const { return handle_ >= 0; }

 private:
  int handle_ = -1;  // VoiBox's handle being dragged, -1: none
  bool wholeBox_ = false;
  double lastX_ = 0, lastY_ = 0;
};

}  // namespace cardio
