#include "render/RaycastDepthTexture.h"

#include <vtkOpenGLRenderWindow.h>
#include <vtkTextureObject.h>

namespace cardio {

RaycastDepthTexture::RaycastDepthTexture() : texture_(vtkSmartPointer<vtkTextureObject>::New()) {}
RaycastDepthTexture::~RaycastDepthTexture() = default;

void RaycastDepthTexture::capture(vtkOpenGLRenderWindow* window, int x, int y, int w, int h) {
  const bool sameSize = texture_->GetHandle() && texture_->GetContext() == window &&
                        static_cast<int>(texture_->GetWidth()) == w &&
                        static_cast<int>(texture_->GetHeight()) == h;
  if (!sameSize) {
    texture_->SetContext(window);
    texture_->SetMinificationFilter(vtkTextureObject::Nearest);
    texture_->SetMagnificationFilter(vtkTextureObject::Nearest);
    texture_->AllocateDepth(w, h, vtkTextureObject::Float32);
  }
  texture_->CopyFromFrameBuffer(x, y, 0, 0, w, h);
}

void RaycastDepthTexture::release(vtkWindow* window) { texture_->ReleaseGraphicsResources(window); }

}  // namespace cardio
