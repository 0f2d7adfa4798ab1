#include "core/raycast/RgbaImage.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace cardio {

RgbaImage::RgbaImage(int width, int height, bool withDepth) : width_(width), height_(height) {
  if (width <= 0 || height <= 0 || width > 65536 || height > 65536)
    throw std::invalid_argument("image size must be positive, got " + std::to_string(width) + "x" +
                                std::to_string(height));
  rgba_.assign(4 * pixelCount(), 0.0f);
  if (withDepth) enableDepth();
}

void RgbaImage::fill(float r, float g, float b, float a) {
  for (std::size_t p = 0; p < pixelCount(); ++p) {
    rgba_[4 * p + 0] = r;
    rgba_[4 * p + 1] = g;
    rgba_[4 * p + 2] = b;
    rgba_[4 * p + 3] = a;
  }
}

void RgbaImage::enableDepth(float value) {
  if (depth_.empty()) depth_.assign(pixelCount(), value);
}

RgbaImage RgbaImage::quantized8() const {
  RgbaImage out = *this;
  for (float& v : out.rgba_) v = std::round(std::clamp(v, 0.0f, 1.0f) * 255.0f) / 255.0f;
  return out;
}

}  // namespace cardio
