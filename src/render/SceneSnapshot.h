#pragma once
// Frames of a CardiacScene drawn off screen (an X server is still needed: Debian's VTK is
// GLX-only) and read back as RgbaImage, for exports without a window: `cardio4d movie` and the
// 3D picture of `cardio4d report`. The scene's renderer stays in the window while this lives.
#include <string>

#include <vtkSmartPointer.h>

#include "core/raycast/RgbaImage.h"

class vtkRenderWindow;

namespace cardio {

class CardiacScene;

class SceneSnapshot {
 public:
  // A width x height offscreen window on the scene; where HWRC cannot run there the scene falls
  // back to SOFTRC and notice() says why.
  SceneSnapshot(CardiacScene& scene, int width, int height);
  ~SceneSnapshot();
  SceneSnapshot(const SceneSnapshot&) = delete;
  SceneSnapshot& operator=(const SceneSnapshot&) = delete;

  // Renders the scene as it stands (phase, cardiac time, camera) and reads the 8-bit window
  // back; a frame HWRC failed on is drawn again by the fallback.
  RgbaImage render();
  // The latest fallback message, "" when none.
  const std::string& notice() const { return notice_; }

 private:
  CardiacScene& scene_;
  vtkSmartPointer<vtkRenderWindow> window_;
  int width_, height_;
  std::string notice_;
};

}  // namespace cardio
