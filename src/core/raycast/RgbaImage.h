#pragma once
// A W x H image of linear float RGBA (premultiplied by nothing: rgb is what the screen shows,
// alpha the accumulated opacity), with an optional float depth plane. Row 0 is the bottom row,
// as OpenGL and vtkRenderWindow read back.
#include <cstddef>
#include <vector>

namespace cardio {

class RgbaImage {
 public:
  RgbaImage() = default;
  // Throws std::invalid_argument when a side is not positive.
  RgbaImage(int width, int height, bool withDepth = false);

  int width() const { return width_; }
  int height() const { return height_; }
  std::size_t pixelCount() const { return static_cast<std::size_t>(width_) * height_; }
  bool empty() const { return pixelCount() == 0; }
  bool sameSize(const RgbaImage& other) const {
    return width_ == other.width_ && height_ == other.height_;
  }

  // Four floats (r, g, b, a) of pixel (x, y), y = 0 at the bottom.
  float* pixel(int x, int y) { return &rgba_[4 * offset(x, y)]; }
  const float* pixel(int x, int y) const { return &rgba_[4 * offset(x, y)]; }
  std::vector<float>& rgba() { return rgba_; }
  const std::vector<float>& rgba() const { return rgba_; }
  void fill(float r, float g, float b, float a);
  // The image as an 8-bit display shows it: every channel rounded to k/255.
  RgbaImage quantized8() const;

  bool hasDepth() const { return !depth_.empty(); }
  // Allocates the depth plane (filled with `value`) if absent.
  void enableDepth(float value = 1.0f);
  float depth(int x, int y) const { return depth_[offset(x, y)]; }
  float& depth(int x, int y) { return depth_[offset(x, y)]; }
  const std::vector<float>& depthPlane() const { return depth_; }

 private:
  std::size_t offset(int x, int y) const { return static_cast<std::size_t>(y) * width_ + x; }

  int width_ = 0, height_ = 0;
  std::vector<float> rgba_;
  std::vector<float> depth_;
};

}  // namespace cardio
