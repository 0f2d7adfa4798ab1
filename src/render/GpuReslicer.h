#pragma once
// The GLSL reslice: shaders/reslice.frag drawn as a full-screen quad into an RGBA32F target the
// size of the plane and read back as HU, sampling the phases a PhaseTextureSet holds resident
// (one phase, or the two bracketing a cardiac time blended per sample). It walks the same
// ResliceLattice with the same inside test, interpolation and slab folding as the CPU Reslicer,
// and MIP / MinIP as the field's exact extreme along the slab (shaders/line_extreme.glsl, the
// walk of core/mpr/LineExtreme), so the two agree within float rounding (docs/MPR.md states the
// bound).
#include <vtkNew.h>
#include <vtkSmartPointer.h>

#include <map>
#include <memory>
#include <string>

#include "core/mpr/ReslicePlane.h"
#include "core/mpr/Reslicer.h"
#include "core/mpr/SliceImage.h"

class vtkOpenGLFramebufferObject;
class vtkOpenGLQuadHelper;
class vtkOpenGLRenderWindow;
class vtkTextureObject;
class vtkWindow;

namespace cardio {

class PhaseTextureSet;

class GpuReslicer {
 public:
  explicit GpuReslicer(const Reslicer::Options& options = {});
  ~GpuReslicer();
  const Reslicer::Options& options() const { return options_; }
  void setOptions(const Reslicer::Options& options) { options_ = options; }

  // Phase `phase` of `textures` (made resident in `window` first). Throws std::runtime_error
  // when the GL is older than 3.3 or the shader does not compile, std::invalid_argument as
  // Reslicer.
  SliceImage reslicePhase(vtkOpenGLRenderWindow* window, PhaseTextureSet& textures,
                          std::size_t phase, const ReslicePlane& plane);
  // Cardiac time `fraction` of R-R: the bracketing phases blended (PhaseSeries::bracket).
  SliceImage resliceTime(vtkOpenGLRenderWindow* window, PhaseTextureSet& textures, double fraction,
                         const ReslicePlane& plane);
  void release(vtkWindow* window);

 private:
  SliceImage draw(vtkOpenGLRenderWindow* window, PhaseTextureSet& textures, std::size_t first,
                  std::size_t second, double weight, const ReslicePlane& plane);
  vtkOpenGLQuadHelper* program(vtkOpenGLRenderWindow* window, bool twoPhases);
  void prepareTarget(vtkOpenGLRenderWindow* window, int width, int height);

  Reslicer::Options options_;
  std::string vertexSource_, fragmentSource_;
  vtkOpenGLRenderWindow* window_ = nullptr;
  std::map<bool, std::unique_ptr<vtkOpenGLQuadHelper>> programs_;  // by TWO_PHASES
  vtkSmartPointer<vtkTextureObject> target_;
  vtkSmartPointer<vtkOpenGLFramebufferObject> framebuffer_;
};

}  // namespace cardio
