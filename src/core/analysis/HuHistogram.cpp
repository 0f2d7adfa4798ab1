#include "core/analysis/HuHistogram.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace cardio {

HuHistogram::HuHistogram(const PhaseSeries& series, int bins, double huMin, double huMax)
    : huMin_(huMin), huMax_(huMax) {
  if (bins < 1 || !(huMax > huMin)) throw std::invalid_argument("HU histogram: bad bins or range");
  counts_.assign(static_cast<std::size_t>(bins), 0);
  // int16 voxels: count each value once, then map the 65536 values to bins.
  std::vector<std::uint64_t> values(65536, 0);
  for (std::size_t p = 0; p < series.size(); ++p) {
    const Volume& v = series.phase(p).volume;
    const int16_t* d = v.data();
    for (std::size_t i = 0; i < v.voxelCount(); ++i) ++values[static_cast<std::uint16_t>(d[i])];
    total_ += v.voxelCount();
  }
  padding_ = values[static_cast<std::uint16_t>(kPaddingHu)];
  values[static_cast<std::uint16_t>(kPaddingHu)] = 0;
  total_ -= padding_;
  const double scale = bins / (huMax - huMin);
  for (int value = -32768; value < 32768; ++value) {
    const std::uint64_t n = values[static_cast<std::uint16_t>(value)];
    if (!n) continue;
    const long bin = static_cast<long>(std::floor((value - huMin) * scale));
    counts_[static_cast<std::size_t>(std::clamp(bin, 0L, static_cast<long>(bins) - 1))] += n;
  }
}

std::vector<float> HuHistogram::logScaled() const {
  const std::uint64_t top = *std::max_element(counts_.begin(), counts_.end());
  std::vector<float> out(counts_.size(), 0.0f);
  if (top == 0) return out;
  const double norm = std::log1p(static_cast<double>(top));
  for (std::size_t b = 0; b < counts_.size(); ++b)
    out[b] = static_cast<float>(std::log1p(static_cast<double>(counts_[b])) / norm);
  return out;
}

}  // namespace cardio
