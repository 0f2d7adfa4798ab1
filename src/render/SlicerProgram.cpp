#include "render/SlicerProgram.h"

#include <vtkOpenGLBufferObject.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLShaderCache.h>
#include <vtkOpenGLVertexArrayObject.h>
#include <vtkShaderProgram.h>
#include <vtk_glew.h>

#include "render/ShaderLibrary.h"

namespace cardio {

SlicerProgram::SlicerProgram()
    : vertexSource_(ShaderLibrary::compose("slicer.vert")),
      fragmentSource_(ShaderLibrary::compose("slicer.frag")) {}
SlicerProgram::~SlicerProgram() = default;

std::string SlicerProgram::prepare(vtkOpenGLRenderWindow* window) {
  if (window_ == window) return failure_;
  release(window_);
  window_ = window;
  int major = 0, minor = 0;
  window->GetOpenGLVersion(major, minor);
  if (major < 3 || (major == 3 && minor < 3)) {
    failure_ = "3DTM needs OpenGL 3.3, this context has " + std::to_string(major) + "." +
               std::to_string(minor);
    return failure_;
  }
  program_ = window->GetShaderCache()->ReadyShaderProgram(vertexSource_.c_str(),
                                                          fragmentSource_.c_str(), "");
  failure_ = program_ ? "" : "3DTM: the slicer shaders did not compile or link on this GL";
  return failure_;
}

vtkShaderProgram* SlicerProgram::bind(vtkOpenGLRenderWindow* window) {
  if (window != window_ || !program_) return nullptr;
  return window->GetShaderCache()->ReadyShaderProgram(program_);
}

void SlicerProgram::draw(const std::vector<float>& triangles) {
  if (triangles.empty()) return;
  vertexArray_->Bind();
  vertices_->Upload(triangles, vtkOpenGLBufferObject::ArrayBuffer);
  if (!attributesBound_)
    attributesBound_ = vertexArray_->AddAttributeArray(program_, vertices_, "vertexWorld", 0,
                                                       3 * sizeof(float), VTK_FLOAT, 3, false);
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(triangles.size() / 3));
  vertexArray_->Release();
}

void SlicerProgram::release(vtkWindow* window) {
  if (program_ && window) program_->ReleaseGraphicsResources(window);
  vertexArray_->ReleaseGraphicsResources();
  vertices_->ReleaseGraphicsResources();
  attributesBound_ = false;
  program_ = nullptr;
  window_ = nullptr;
  failure_.clear();
}

}  // namespace cardio
