#pragma once
// The opaque depth HWRC's rays stop at: a copy of the renderer's viewport of the depth buffer,
// taken after the opaque geometry was drawn and before the volume is.
#include <vtkSmartPointer.h>
#include <vtkTextureObject.h>

class vtkOpenGLRenderWindow;

class vtkWindow;

namespace cardio {

class RaycastDepthTexture {
 public:
  RaycastDepthTexture();
  ~RaycastDepthTexture();

  // Copies the w x h depth rectangle at (x, y) of the bound framebuffer.
  void capture(vtkOpenGLRenderWindow* window, int x, int y, int w, int h);
  vtkTextureObject* texture() const { return texture_; }
  void release(vtkWindow* window);

 private:
  vtkSmartPointer<vtkTextureObject> texture_;
};

}  // namespace cardio
