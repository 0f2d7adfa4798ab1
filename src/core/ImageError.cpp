#include "core/ImageError.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace cardio {

namespace {

void requireSameSize(const RgbaImage& a, const RgbaImage& b) {
  if (!a.sameSize(b))
    throw std::invalid_argument("images differ in size: " + std::to_string(a.width()) + "x" +
                                std::to_string(a.height()) + " vs " + std::to_string(b.width()) +
                                "x" + std::to_string(b.height()));
}

template <typename Selected>
ImageError measure(const RgbaImage& a, const RgbaImage& b, Selected selected) {
  ImageError e;
  double sumSq = 0.0, sumAbs = 0.0;
  const float* pa = a.rgba().data();
  const float* pb = b.rgba().data();
  for (std::size_t p = 0; p < a.pixelCount(); ++p) {
    if (!selected(p)) continue;
    ++e.pixels;
    for (int c = 0; c < 3; ++c) {
      const double d = 255.0 * (static_cast<double>(pa[4 * p + c]) - pb[4 * p + c]);
      sumSq += d * d;
      sumAbs += std::abs(d);
      e.maxAbs = std::max(e.maxAbs, std::abs(d));
    }
  }
  e.rmse = e.pixels ? std::sqrt(sumSq / (3.0 * e.pixels)) : 0.0;
  e.meanAbs = e.pixels ? sumAbs / (3.0 * e.pixels) : 0.0;
  e.psnr = e.rmse > 0 ? 20.0 * std::log10(255.0 / e.rmse) : std::numeric_limits<double>::infinity();
  return e;
}

}  // namespace

ImageError ImageError::footprint(const RgbaImage& a, const RgbaImage& b, double alphaThreshold) {
  requireSameSize(a, b);
  const float* pa = a.rgba().data();
  const float* pb = b.rgba().data();
  return measure(a, b, [&](std::size_t p) {
    return pa[4 * p + 3] > alphaThreshold || pb[4 * p + 3] > alphaThreshold;
  });
}

ImageError ImageError::masked(const RgbaImage& a, const RgbaImage& b,
                              const std::vector<std::uint8_t>& mask) {
  requireSameSize(a, b);
  if (mask.size() != a.pixelCount())
    throw std::invalid_argument("error mask has " + std::to_string(mask.size()) + " entries for " +
                                std::to_string(a.pixelCount()) + " pixels");
  return measure(a, b, [&](std::size_t p) { return mask[p] != 0; });
}

ImageError ImageError::whole(const RgbaImage& a, const RgbaImage& b) {
  requireSameSize(a, b);
  return measure(a, b, [](std::size_t) { return true; });
}

}  // namespace cardio
