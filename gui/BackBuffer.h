#pragma once
// Reading the window's back buffer: framebuffer 0, where VTK blitted the scene and ImGui draws
// the panels (screenshots and movies of the window or one view).
#include "core/raycast/RgbaImage.h"

namespace cardio {

// The rectangle (x, y: its bottom-left pixel) as 8-bit RGB in an RgbaImage, alpha 1, row 0 at
// the bottom as GL reads; the GLFW window's context must be current.
RgbaImage readBackBuffer(int x, int y, int width, int height);

}  // namespace cardio
