#include "render/RenderTarget.h"

#include <vtkOpenGLRenderWindow.h>
#include <vtkRenderer.h>
#include <vtk_glew.h>

namespace cardio {

std::string prepareRenderTarget(vtkRenderer* renderer, const std::string& mapperName,
                                vtkOpenGLRenderWindow*& window) {
  window = vtkOpenGLRenderWindow::SafeDownCast(renderer->GetRenderWindow());
  if (!window) return mapperName + ": needs an OpenGL render window";
  window->MakeCurrent();
  GLint samples = 0;
  glGetIntegerv(GL_SAMPLES, &samples);
  if (samples == 0) return "";
  window = nullptr;
  return mapperName + " needs a single-sampled framebuffer, this one has " +
         std::to_string(samples) + " samples: call SetMultiSamples(0) on the window";
}

}  // namespace cardio
