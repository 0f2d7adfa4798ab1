#pragma once
// The GL state both of our mappers draw with, set for one scope and restored after it:
// premultiplied "over" blending (pixel = C + (1 - A) * what is already there), no depth test
// or depth writes (rays and slices stop at the copied opaque depth, RaycastDepthTexture), no
// face culling.
#include <vtkOpenGLState.h>

namespace cardio {

class PremultipliedOver {
 public:
  explicit PremultipliedOver(vtkOpenGLState* state);
  PremultipliedOver(const PremultipliedOver&) = delete;
  PremultipliedOver& operator=(const PremultipliedOver&) = delete;

 private:
  vtkOpenGLState::ScopedglEnableDisable blend_, depthTest_, cullFace_;
  vtkOpenGLState::ScopedglBlendFuncSeparate blendFunc_;
  vtkOpenGLState::ScopedglDepthMask depthMask_;
};

}  // namespace cardio
