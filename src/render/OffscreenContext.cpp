#include "render/OffscreenContext.h"

#include <vtkOpenGLRenderWindow.h>
#include <vtkRenderWindow.h>

#include <stdexcept>

#include "render/SharedXDisplay.h"

namespace cardio {

OffscreenContext::OffscreenContext() {
  attachSharedXDisplay(window_);
  window_->SetOffScreenRendering(1);
  window_->SetSize(64, 64);
  gl_ = vtkOpenGLRenderWindow::SafeDownCast(window_);
  if (!gl_) throw std::runtime_error("the render window is not an OpenGL window");
  gl_->Initialize();
  gl_->MakeCurrent();
}

OffscreenContext::~OffscreenContext() = default;

}  // namespace cardio
