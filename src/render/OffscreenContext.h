#pragma once
// An off-screen GL context with no renderer in it, for GPU work that draws into its own targets
// (the GLSL reslice): an off-screen render window on the process's shared X connection.
#include <vtkNew.h>

class vtkOpenGLRenderWindow;
class vtkRenderWindow;

namespace cardio {

class OffscreenContext {
 public:
  // Throws std::runtime_error when no X server answers or the window is not an OpenGL one.
  OffscreenContext();
  ~OffscreenContext();
  vtkOpenGLRenderWindow* window() const { return gl_; }

 private:
  vtkNew<vtkRenderWindow> window_;
  vtkOpenGLRenderWindow* gl_ = nullptr;
};

}  // namespace cardio
