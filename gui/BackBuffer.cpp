#include "BackBuffer.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <cstddef>
#include <vector>

namespace cardio {

// GL entry points past 1.1 come from the context (GLFW's loader), not from libGL's exports.
RgbaImage readBackBuffer(int x, int y, int width, int height) {
  using BindFramebuffer = void (*)(unsigned, unsigned);
  using ReadPixels = void (*)(int, int, int, int, unsigned, unsigned, void*);
  using ReadBuffer = void (*)(unsigned);
  using PixelStore = void (*)(unsigned, int);
  const auto bind = reinterpret_cast<BindFramebuffer>(glfwGetProcAddress("glBindFramebuffer"));
  const auto read = reinterpret_cast<ReadPixels>(glfwGetProcAddress("glReadPixels"));
  const auto buffer = reinterpret_cast<ReadBuffer>(glfwGetProcAddress("glReadBuffer"));
  const auto store = reinterpret_cast<PixelStore>(glfwGetProcAddress("glPixelStorei"));
  constexpr unsigned kReadFramebuffer = 0x8CA8, kBack = 0x0405, kRgb = 0x1907,
                     kUnsignedByte = 0x1401, kPackAlignment = 0x0D05;
  std::vector<unsigned char> rgb(static_cast<std::size_t>(3) * width * height);
  bind(kReadFramebuffer, 0);
  buffer(kBack);
  store(kPackAlignment, 1);
  read(x, y, width, height, kRgb, kUnsignedByte, rgb.data());
  RgbaImage image(width, height);
  for (std::size_t p = 0; p < image.pixelCount(); ++p) {
    for (int ch = 0; ch < 3; ++ch) image.rgba()[4 * p + ch] = rgb[3 * p + ch] / 255.0f;
    image.rgba()[4 * p + 3] = 1.0f;
  }
  return image;
}

}  // namespace cardio
