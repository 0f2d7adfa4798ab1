#pragma once
// A resliced image: W x H float HU, row 0 at the bottom (as RgbaImage and ReslicePlane), and for
// each pixel whether any of its samples fell inside the volume (else it holds the padding).
#include <cstddef>
#include <cstdint>
#include <vector>

namespace cardio {

class SliceImage {
 public:
  SliceImage() = default;
  // Throws std::invalid_argument when a side is not positive.
  SliceImage(int width, int height, float fill);

  int width() const { return width_; }
  int height() const { return height_; }
  std::size_t pixelCount() const { return hu_.size(); }
  float& at(int x, int y) { return hu_[offset(x, y)]; }
  float at(int x, int y) const { return hu_[offset(x, y)]; }
  bool inside(int x, int y) const { return inside_[offset(x, y)] != 0; }
  float* data() { return hu_.data(); }
  const float* data() const { return hu_.data(); }
  uint8_t* insideMask() { return inside_.data(); }
  const uint8_t* insideMask() const { return inside_.data(); }

  // HU statistics over the pixels inside the volume (padding excluded); all zero when none is.
  struct Statistics {
    std::size_t count = 0;
    double mean = 0, sd = 0, min = 0, max = 0;  // sd: population standard deviation
  };
  Statistics statistics() const;
  // Largest |a - b| over all pixels; throws std::invalid_argument when the sizes differ.
  static double maxAbsDifference(const SliceImage& a, const SliceImage& b);

 private:
  std::size_t offset(int x, int y) const { return static_cast<std::size_t>(y) * width_ + x; }
  int width_ = 0, height_ = 0;
  std::vector<float> hu_;
  std::vector<uint8_t> inside_;
};

}  // namespace cardio
