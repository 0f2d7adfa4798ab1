#include "core/mpr/SliceImage.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace cardio {

SliceImage::SliceImage(int width, int height, float fill) : width_(width), height_(height) {
  if (width <= 0 || height <= 0)
    throw std::invalid_argument("slice image: size must be positive, got " + std::to_string(width) +
                                "x" + std::to_string(height));
  hu_.assign(static_cast<std::size_t>(width) * height, fill);
  inside_.assign(hu_.size(), 0);
}

SliceImage::Statistics SliceImage::statistics() const {
  Statistics s;
  double sum = 0, sum2 = 0;
  for (std::size_t i = 0; i < hu_.size(); ++i) {
    if (!inside_[i]) continue;
    const double v = hu_[i];
    s.min = s.count ? std::min(s.min, v) : v;
    s.max = s.count ? std::max(s.max, v) : v;
    sum += v;
    sum2 += v * v;
    ++s.count;
  }
  if (s.count) {
    s.mean = sum / s.count;
    s.sd = std::sqrt(std::max(0.0, sum2 / s.count - s.mean * s.mean));
  }
  return s;
}

double SliceImage::maxAbsDifference(const SliceImage& a, const SliceImage& b) {
  if (a.width_ != b.width_ || a.height_ != b.height_)
    throw std::invalid_argument("slice images differ in size");
  double worst = 0;
  for (std::size_t i = 0; i < a.hu_.size(); ++i)
    worst = std::max(worst, std::abs(double(a.hu_[i]) - b.hu_[i]));
  return worst;
}

}  // namespace cardio
