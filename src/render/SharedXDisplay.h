#pragma once
// Debian's VTK is GLX-only, so every render window needs an X connection. On some hosts (seen
// on our sandboxed CI machines under Xvfb) XOpenDisplay fails now and then with EAGAIN, and VTK
// then aborts the process. So each process opens one connection, retrying, and hands it to every
// window it makes.
class vtkRenderWindow;

namespace cardio {

// Gives `window` the process's X connection (opened on first use, with retries). Throws
// std::runtime_error naming $DISPLAY when no X server answers. No-op for non-X windows.
void attachSharedXDisplay(vtkRenderWindow* window);

}  // namespace cardio
