#include "render/PremultipliedOver.h"

#include <vtk_glew.h>

namespace cardio {

PremultipliedOver::PremultipliedOver(vtkOpenGLState* state)
    : blend_(state, GL_BLEND),
      depthTest_(state, GL_DEPTH_TEST),
      cullFace_(state, GL_CULL_FACE),
      blendFunc_(state),
      depthMask_(state) {
  state->vtkglEnable(GL_BLEND);
  state->vtkglBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  state->vtkglDisable(GL_DEPTH_TEST);
  state->vtkglDisable(GL_CULL_FACE);
  state->vtkglDepthMask(GL_FALSE);
}

}  // namespace cardio
