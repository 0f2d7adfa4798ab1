#pragma once
// What our mappers need of the framebuffer they draw into, checked once per frame: an OpenGL
// window, made current, that is single-sampled (the opaque depth they stop rays at cannot be
// copied out of a multisampled framebuffer, VTK's default window).
#include <string>

class vtkOpenGLRenderWindow;
class vtkRenderer;

namespace cardio {

// Sets `window` and returns "" when `renderer` can be drawn into; else the reason, naming
// `mapperName`, and `window` is null.
std::string prepareRenderTarget(vtkRenderer* renderer, const std::string& mapperName,
                                vtkOpenGLRenderWindow*& window);

}  // namespace cardio
