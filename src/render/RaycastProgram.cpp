#include "render/RaycastProgram.h"

#include <vtkOpenGLQuadHelper.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLShaderCache.h>
#include <vtkShaderProgram.h>

#include "render/ShaderLibrary.h"

namespace cardio {

RaycastProgram::RaycastProgram(const std::string& fragment)
    : vertexSource_(ShaderLibrary::compose("raycast.vert")),
      fragmentSource_(ShaderLibrary::compose(fragment)) {}
RaycastProgram::~RaycastProgram() = default;

std::string RaycastProgram::glVersionProblem(vtkOpenGLRenderWindow* window) {
  int major = 0, minor = 0;
  window->GetOpenGLVersion(major, minor);
  if (major > 3 || (major == 3 && minor >= 3)) return "";
  return "HWRC needs OpenGL 3.3, this context has " + std::to_string(major) + "." +
         std::to_string(minor);
}

std::string RaycastProgram::withDefines(const std::string& defines) const {
  // GLSL wants #version first: the defines go right after its line.
  std::string source = fragmentSource_;
  auto version = source.find("#version");
  while (version != std::string::npos && version > 0 && source[version - 1] != '\n')
    version = source.find("#version", version + 1);  // skip mentions inside comments
  const auto lineEnd = version == std::string::npos ? 0 : source.find('\n', version) + 1;
  return source.insert(lineEnd, defines);
}

void RaycastProgram::compile(vtkOpenGLRenderWindow* window, const std::string& defines,
                             Variant& variant) {
  variant.failure = glVersionProblem(window);
  if (!variant.failure.empty()) return;
  const std::string fragment = withDefines(defines);
  ++compileCount_;
  // Compile through the cache first: the quad helper would bind attributes of a null program.
  if (!window->GetShaderCache()->ReadyShaderProgram(vertexSource_.c_str(), fragment.c_str(), "")) {
    variant.failure = "HWRC: the raycast shaders did not compile or link on this GL";
    return;
  }
  variant.quad =
      std::make_unique<vtkOpenGLQuadHelper>(window, vertexSource_.c_str(), fragment.c_str(), "");
}

std::string RaycastProgram::prepare(vtkOpenGLRenderWindow* window, const std::string& defines) {
  if (window_ != window) {
    variants_.clear();
    window_ = window;
  }
  auto found = variants_.find(defines);
  if (found == variants_.end()) {
    found = variants_.emplace(defines, Variant{}).first;
    compile(window, defines, found->second);
  }
  current_ = &found->second;
  return current_->failure;
}

vtkShaderProgram* RaycastProgram::bind(vtkOpenGLRenderWindow* window) {
  if (!current_ || !current_->quad || !current_->quad->Program) return nullptr;
  return window->GetShaderCache()->ReadyShaderProgram(current_->quad->Program);
}

void RaycastProgram::draw() { current_->quad->Render(); }

void RaycastProgram::release(vtkWindow* window) {
  for (auto& [defines, variant] : variants_) {
    if (!variant.quad) continue;
    if (variant.quad->Program) variant.quad->Program->ReleaseGraphicsResources(window);
    variant.quad->ReleaseGraphicsResources(window);
  }
  variants_.clear();
  current_ = nullptr;
  window_ = nullptr;
}

}  // namespace cardio
