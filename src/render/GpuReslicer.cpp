#include "render/GpuReslicer.h"

#include <vtkImageData.h>
#include <vtkOpenGLFramebufferObject.h>
#include <vtkOpenGLQuadHelper.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLShaderCache.h>
#include <vtkOpenGLState.h>
#include <vtkShaderProgram.h>
#include <vtkTextureObject.h>
#include <vtk_glew.h>

#include <stdexcept>
#include <vector>

#include "core/mpr/ResliceLattice.h"
#include "render/PhaseTextureSet.h"
#include "render/ShaderLibrary.h"

namespace cardio {

namespace {

// GLSL wants #version first: the define goes right after its line.
std::string withTwoPhases(std::string source) {
  auto version = source.find("#version");
  while (version != std::string::npos && version > 0 && source[version - 1] != '\n')
    version = source.find("#version", version + 1);
  const auto lineEnd = version == std::string::npos ? 0 : source.find('\n', version) + 1;
  return source.insert(lineEnd, "#define TWO_PHASES\n");
}

void setVec3(vtkShaderProgram* p, const char* name, const Vec3& v) {
  const float f[3] = {float(v[0]), float(v[1]), float(v[2])};
  p->SetUniform3f(name, f);
}

int slabModeIndex(SlabMode mode) {
  switch (mode) {
    case SlabMode::Mip:
      return 1;
    case SlabMode::MinIp:
      return 2;
    case SlabMode::Mean:
      return 3;
    default:
      return 0;
  }
}

}  // namespace

GpuReslicer::GpuReslicer(const Reslicer::Options& options)
    : options_(options),
      vertexSource_(ShaderLibrary::compose("reslice.vert")),
      fragmentSource_(ShaderLibrary::compose("reslice.frag")) {}

GpuReslicer::~GpuReslicer() = default;

vtkOpenGLQuadHelper* GpuReslicer::program(vtkOpenGLRenderWindow* window, bool twoPhases) {
  if (window_ != window) {
    programs_.clear();
    target_ = nullptr;
    framebuffer_ = nullptr;
    window_ = window;
  }
  auto& quad = programs_[twoPhases];
  if (!quad) {
    int major = 0, minor = 0;
    window->GetOpenGLVersion(major, minor);
    if (major < 3 || (major == 3 && minor < 3))
      throw std::runtime_error("GPU reslice needs OpenGL 3.3, this context has " +
                               std::to_string(major) + "." + std::to_string(minor));
    const std::string fragment = twoPhases ? withTwoPhases(fragmentSource_) : fragmentSource_;
    // Compile through the cache first: the quad helper would bind attributes of a null program.
    if (!window->GetShaderCache()->ReadyShaderProgram(vertexSource_.c_str(), fragment.c_str(), ""))
      throw std::runtime_error("GPU reslice: shaders/reslice.frag did not compile or link");
    quad =
        std::make_unique<vtkOpenGLQuadHelper>(window, vertexSource_.c_str(), fragment.c_str(), "");
  }
  return quad.get();
}

void GpuReslicer::prepareTarget(vtkOpenGLRenderWindow* window, int width, int height) {
  if (target_ && int(target_->GetWidth()) == width && int(target_->GetHeight()) == height) return;
  target_ = vtkSmartPointer<vtkTextureObject>::New();
  target_->SetContext(window);
  target_->SetInternalFormat(GL_RGBA32F);
  target_->SetFormat(GL_RGBA);
  target_->SetDataType(GL_FLOAT);
  if (!target_->Allocate2D(width, height, 4, VTK_FLOAT))
    throw std::runtime_error("GPU reslice: the GL refused a " + std::to_string(width) + "x" +
                             std::to_string(height) + " float target");
  framebuffer_ = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
  framebuffer_->SetContext(window);
  framebuffer_->SaveCurrentBindingsAndBuffers();
  framebuffer_->Bind();
  framebuffer_->AddColorAttachment(0, target_);
  framebuffer_->RestorePreviousBindingsAndBuffers();
}

SliceImage GpuReslicer::reslicePhase(vtkOpenGLRenderWindow* window, PhaseTextureSet& textures,
                                     std::size_t phase, const ReslicePlane& plane) {
  return draw(window, textures, phase, phase, 0.0, plane);
}

SliceImage GpuReslicer::resliceTime(vtkOpenGLRenderWindow* window, PhaseTextureSet& textures,
                                    double fraction, const ReslicePlane& plane) {
  const PhaseSeries::Bracket b = textures.series().bracket(fraction);
  return draw(window, textures, b.first, b.second, b.weight, plane);
}

SliceImage GpuReslicer::draw(vtkOpenGLRenderWindow* window, PhaseTextureSet& textures,
                             std::size_t first, std::size_t second, double weight,
                             const ReslicePlane& plane) {
  const VolumeGeometry& geometry = textures.series().geometry();
  const ResliceLattice lattice =
      ResliceLattice::build(geometry, plane, options_.slabMm, options_.mode);
  window->MakeCurrent();
  textures.update(window, first);
  vtkTextureObject* a = textures.texture(first);
  vtkTextureObject* b = textures.texture(second);
  if (!a || !b)
    throw std::runtime_error("GPU reslice: phases " + std::to_string(first) + " and " +
                             std::to_string(second) + " are not both resident");
  const bool twoPhases = second != first && weight > 0.0;
  vtkOpenGLQuadHelper* quad = program(window, twoPhases);
  const int w = plane.width(), h = plane.height();
  prepareTarget(window, w, h);

  vtkOpenGLState* state = window->GetState();
  vtkOpenGLState::ScopedglViewport viewport(state);
  vtkOpenGLState::ScopedglEnableDisable blend(state, GL_BLEND);
  vtkOpenGLState::ScopedglEnableDisable depth(state, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglEnableDisable scissor(state, GL_SCISSOR_TEST);
  framebuffer_->SaveCurrentBindingsAndBuffers();
  framebuffer_->Bind();
  framebuffer_->ActivateBuffer(0);
  state->vtkglViewport(0, 0, w, h);
  state->vtkglDisable(GL_BLEND);
  state->vtkglDisable(GL_DEPTH_TEST);
  state->vtkglDisable(GL_SCISSOR_TEST);
  vtkShaderProgram* p = window->GetShaderCache()->ReadyShaderProgram(quad->Program);
  a->Activate();
  p->SetUniformi("volumeHu", a->GetTextureUnit());
  if (twoPhases) {
    b->Activate();
    p->SetUniformi("volumeHuNext", b->GetTextureUnit());
    p->SetUniformf("phaseWeight", float(weight));
  }
  const auto& n = geometry.dimensions;
  setVec3(p, "volumeDimensions", {double(n[0]), double(n[1]), double(n[2])});
  setVec3(p, "latticeOrigin", lattice.origin);
  setVec3(p, "latticeStepX", lattice.stepX);
  setVec3(p, "latticeStepY", lattice.stepY);
  setVec3(p, "latticeStepSample", lattice.stepSample);
  p->SetUniformi("samples", lattice.samples);
  p->SetUniformi("slabMode", slabModeIndex(options_.mode));
  p->SetUniformi("nearestVoxel", options_.interpolation == ResliceInterpolation::Nearest);
  p->SetUniformi("sampledExtremes", options_.sampledExtremes);
  p->SetUniformf("padding", options_.padding);
  quad->Render();

  std::vector<float> rgba(std::size_t(w) * h * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_FLOAT, rgba.data());
  a->Deactivate();
  if (twoPhases) b->Deactivate();
  framebuffer_->RestorePreviousBindingsAndBuffers();

  SliceImage image(w, h, options_.padding);
  for (std::size_t i = 0; i < image.pixelCount(); ++i) {
    image.data()[i] = rgba[4 * i];
    image.insideMask()[i] = rgba[4 * i + 1] > 0.5f;
  }
  return image;
}

void GpuReslicer::release(vtkWindow* window) {
  for (auto& [two, quad] : programs_) {
    if (!quad) continue;
    if (quad->Program) quad->Program->ReleaseGraphicsResources(window);
    quad->ReleaseGraphicsResources(window);
  }
  programs_.clear();
  if (target_) target_->ReleaseGraphicsResources(window);
  if (framebuffer_) framebuffer_->ReleaseGraphicsResources(window);
  target_ = nullptr;
  framebuffer_ = nullptr;
  window_ = nullptr;
}

}  // namespace cardio
