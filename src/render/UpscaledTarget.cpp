#include "render/UpscaledTarget.h"

#include <vtkOpenGLFramebufferObject.h>
#include <vtkOpenGLQuadHelper.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLShaderCache.h>
#include <vtkOpenGLState.h>
#include <vtkShaderProgram.h>
#include <vtkTextureObject.h>
#include <vtk_glew.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "render/ShaderLibrary.h"

namespace cardio {

UpscaledTarget::UpscaledTarget() = default;
UpscaledTarget::~UpscaledTarget() = default;

std::array<int, 2> UpscaledTarget::reducedSize(int w, int h, double scale) {
  const double s = std::clamp(scale, 0.0, 1.0);
  return {std::max(1, static_cast<int>(std::lround(s * w))),
          std::max(1, static_cast<int>(std::lround(s * h)))};
}

void UpscaledTarget::prepare(vtkOpenGLRenderWindow* window, int w, int h) {
  if (window_ != window) {
    color_ = nullptr;
    framebuffer_ = nullptr;
    quad_.reset();
    window_ = window;
  }
  if (!quad_) {
    const std::string vertex = ShaderLibrary::compose("raycast.vert");
    const std::string fragment = ShaderLibrary::compose("upscale.frag");
    // Compile through the cache first: the quad helper would bind attributes of a null program.
    if (!window->GetShaderCache()->ReadyShaderProgram(vertex.c_str(), fragment.c_str(), ""))
      throw std::runtime_error("HWRC: shaders/upscale.frag did not compile or link");
    quad_ = std::make_unique<vtkOpenGLQuadHelper>(window, vertex.c_str(), fragment.c_str(), "");
  }
  if (color_ && static_cast<int>(color_->GetWidth()) == w &&
      static_cast<int>(color_->GetHeight()) == h)
    return;
  color_ = vtkSmartPointer<vtkTextureObject>::New();
  color_->SetContext(window);
  color_->SetInternalFormat(GL_RGBA16F);
  color_->SetFormat(GL_RGBA);
  color_->SetDataType(GL_FLOAT);
  color_->SetMinificationFilter(vtkTextureObject::Linear);
  color_->SetMagnificationFilter(vtkTextureObject::Linear);
  color_->SetWrapS(vtkTextureObject::ClampToEdge);
  color_->SetWrapT(vtkTextureObject::ClampToEdge);
  if (!color_->Allocate2D(w, h, 4, VTK_FLOAT))
    throw std::runtime_error("HWRC: the GL refused a " + std::to_string(w) + "x" +
                             std::to_string(h) + " reduced-resolution target");
  framebuffer_ = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
  framebuffer_->SetContext(window);
  framebuffer_->SaveCurrentBindingsAndBuffers();
  framebuffer_->Bind();
  framebuffer_->AddColorAttachment(0, color_);
  framebuffer_->RestorePreviousBindingsAndBuffers();
}

std::array<int, 4> UpscaledTarget::begin(vtkOpenGLRenderWindow* window, int w, int h,
                                         double scale) {
  const std::array<int, 2> size = reducedSize(w, h, scale);
  prepare(window, size[0], size[1]);
  vtkOpenGLState* state = window->GetState();
  framebuffer_->SaveCurrentBindingsAndBuffers();
  framebuffer_->Bind();
  framebuffer_->ActivateBuffer(0);
  scissor_ = state->GetEnumState(GL_SCISSOR_TEST);
  state->vtkglDisable(GL_SCISSOR_TEST);
  state->vtkglViewport(0, 0, size[0], size[1]);
  const vtkOpenGLState::ScopedglClearColor clearColor(state);
  state->vtkglClearColor(0, 0, 0, 0);
  state->vtkglClear(GL_COLOR_BUFFER_BIT);
  return {0, 0, size[0], size[1]};
}

void UpscaledTarget::end(vtkOpenGLRenderWindow* window, const std::array<int, 4>& viewport) {
  vtkOpenGLState* state = window->GetState();
  framebuffer_->RestorePreviousBindingsAndBuffers();
  if (scissor_) state->vtkglEnable(GL_SCISSOR_TEST);
  state->vtkglViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
  vtkShaderProgram* program = window->GetShaderCache()->ReadyShaderProgram(quad_->Program);
  color_->Activate();
  program->SetUniformi("reduced", color_->GetTextureUnit());
  const float origin[2] = {static_cast<float>(viewport[0]), static_cast<float>(viewport[1])};
  const float size[2] = {static_cast<float>(viewport[2]), static_cast<float>(viewport[3])};
  program->SetUniform2f("viewportOrigin", origin);
  program->SetUniform2f("viewportSize", size);
  quad_->Render();
  color_->Deactivate();
}

void UpscaledTarget::release(vtkWindow* window) {
  if (color_) color_->ReleaseGraphicsResources(window);
  if (framebuffer_) framebuffer_->ReleaseGraphicsResources(window);
  quad_.reset();
  color_ = nullptr;
  framebuffer_ = nullptr;
  window_ = nullptr;
}

}  // namespace cardio
