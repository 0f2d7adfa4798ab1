#pragma once
// HWRC at a reduced render resolution, drawn upscaled (issue 9's resolution control): the rays
// are cast into an offscreen half-float RGBA target of round(scale * w) x round(scale * h)
// pixels, cleared to transparent, which is then drawn over the w x h viewport with linear
// filtering and the blending in force (premultiplied over), so what was drawn before (the
// background, opaque geometry) shows through as at full resolution. The opaque depth stays at
// full resolution; the rays look it up at their pixel centres.
#include <vtkSmartPointer.h>

#include <array>
#include <memory>

class vtkOpenGLFramebufferObject;
class vtkOpenGLQuadHelper;
class vtkOpenGLRenderWindow;
class vtkTextureObject;
class vtkWindow;

namespace cardio {

class UpscaledTarget {
 public:
  UpscaledTarget();
  ~UpscaledTarget();

  // The reduced pixel grid for a w x h viewport at `scale` in (0, 1]: at least 1 x 1.
  static std::array<int, 2> reducedSize(int w, int h, double scale);

  // Binds the cleared reduced target for the w x h viewport at `scale` and sets the GL viewport
  // to it (scissoring off); returns its rectangle {0, 0, w', h'}. Throws std::runtime_error
  // when the GL refuses the target.
  std::array<int, 4> begin(vtkOpenGLRenderWindow* window, int w, int h, double scale);
  // Binds the framebuffer of before again, sets `viewport` {x, y, w, h} and draws the target
  // over it.
  void end(vtkOpenGLRenderWindow* window, const std::array<int, 4>& viewport);
  void release(vtkWindow* window);

 private:
  void prepare(vtkOpenGLRenderWindow* window, int w, int h);

  vtkSmartPointer<vtkTextureObject> color_;
  vtkSmartPointer<vtkOpenGLFramebufferObject> framebuffer_;
  std::unique_ptr<vtkOpenGLQuadHelper> quad_;
  vtkOpenGLRenderWindow* window_ = nullptr;
  bool scissor_ = false;
};

}  // namespace cardio
