#include "render/SharedXDisplay.h"

#include <X11/Xlib.h>
#include <vtkXOpenGLRenderWindow.h>

#include <chrono>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <thread>

namespace cardio {

namespace {
Display* openWithRetries() {
  constexpr int kTries = 50;  // 50 x 20 ms: transient refusals clear within a few tries
  for (int i = 0; i < kTries; ++i) {
    if (Display* display = XOpenDisplay(nullptr)) return display;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  const char* name = std::getenv("DISPLAY");
  throw std::runtime_error(std::string("cannot connect to the X display '") + (name ? name : "") +
                           "': run under xvfb-run -a");
}
}  // namespace

void attachSharedXDisplay(vtkRenderWindow* window) {
  auto* x = vtkXOpenGLRenderWindow::SafeDownCast(window);
  if (!x) return;
  // Opened once and kept for the life of the process: every window of it shares the connection.
  static Display* display = openWithRetries();
  x->SetDisplayId(display);
}

}  // namespace cardio
