#pragma once
// How far one rendering is from another, on the 0..255 scale the paper's comparisons use:
// root-mean-square, mean and largest absolute difference over the RGB channels, and PSNR. Measured
// over the volume's screen footprint (background pixels would dilute the error), over a mask,
// or over the whole image.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/raycast/RgbaImage.h"

namespace cardio {

struct ImageError {
  double rmse = 0.0;     // 0..255 scale
  double maxAbs = 0.0;   // 0..255 scale
  double meanAbs = 0.0;  // 0..255 scale
  double psnr = 0.0;     // dB against a peak of 255; +inf for identical images
  std::size_t pixels = 0;

  // Pixels where either image has alpha > alphaThreshold. All functions throw
  // std::invalid_argument when the images differ in size.
  static ImageError footprint(const RgbaImage& a, const RgbaImage& b, double alphaThreshold = 1e-4);
  // Pixels whose mask byte is non-zero (mask is width*height, row 0 at the bottom).
  static ImageError masked(const RgbaImage& a, const RgbaImage& b,
                           const std::vector<std::uint8_t>& mask);
  static ImageError whole(const RgbaImage& a, const RgbaImage& b);
};

}  // namespace cardio
