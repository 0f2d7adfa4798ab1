#pragma once
// Reading back the linear float colour of a frame drawn through a vtkFramebufferPass with an
// RGBA32F colour texture, not the 8-bit window, so error measurement sees a renderer's own
// precision.
class vtkFramebufferPass;
class vtkRenderWindow;
class vtkRenderer;

#include "core/raycast/RgbaImage.h"

namespace cardio {

// The window's own w x h pixels (its 8-bit colour buffer) as an RgbaImage, row 0 at the bottom.
RgbaImage readWindow(vtkRenderWindow* window, int w, int h);

// The w x h colour of the last frame `target` drew in `window` (made current).
RgbaImage downloadColor(vtkRenderWindow* window, vtkFramebufferPass* target, int w, int h);

// `renderer`'s viewport drawn once more through an RGBA32F target in its own window (whose
// context is current; the phases stay resident), its pass restored after: the linear float
// colour of a view the window shows in 8 bits (the 3D view's EXR screenshot).
RgbaImage renderFloat(vtkRenderer* renderer);

}  // namespace cardio
