#pragma once
// Mouse to camera, the workstation way: left-drag rotates about the focal point, right-drag
// or the wheel dollies, middle-drag or shift+left-drag pans. Window-system neutral: the
// window feeds it button presses, cursor positions (pixels, y down) and wheel steps.
class vtkRenderer;

namespace cardio {

class CameraControl {
 public:
  enum class Drag { none, rotate, dolly, pan };

  explicit CameraControl(vtkRenderer* renderer) : renderer_(renderer) {}

  void begin(Drag drag, double x, double y);
  void end() { drag_ = Drag::none; }
  bool dragging() const { return drag_ != Drag::none; }
  // Moves the camera by the cursor's motion since the last call; `height` is the viewport
  // height in pixels (one viewport height of rotation drag turns the camera 180 degrees).
  void moveTo(double x, double y, int height);
  void wheel(double steps);

 private:
  void rotate(double dx, double dy, int height);
  void dolly(double factor);
  void pan(double dx, double dy, int height);

  vtkRenderer* renderer_;
  Drag drag_ = Drag::none;
  double lastX_ = 0.0, lastY_ = 0.0;
};

}  // namespace cardio
