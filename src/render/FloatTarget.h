#pragma once
// Reading back the linear float colour of a frame drawn through a vtkFramebufferPass with an
// RGBA32F colour texture, not the 8-bit window, so error measurement sees a renderer's own
// precision.
class vtkFramebufferPass;
class vtkRenderWindow;

#include "core/RgbaImage.h"

namespace cardio {

// The w x h colour of the last frame `target` drew in `window` (made current).
RgbaImage downloadColor(vtkRenderWindow* window, vtkFramebufferPass* target, int w, int h);

}  // namespace cardio
