#include "core/raycast/EmptySpaceGrid.h"

#include <algorithm>
#include <cmath>

namespace cardio {

EmptySpaceGrid::EmptySpaceGrid(const Volume& volume) {
  const auto& n = volume.dimensions();
  for (int a = 0; a < 3; ++a) counts_[a] = std::max(1, (n[a] - 1 + kBlockSize - 1) / kBlockSize);
  const std::size_t blocks = static_cast<std::size_t>(counts_[0]) * counts_[1] * counts_[2];
  minimum_.assign(blocks, 0);
  maximum_.assign(blocks, 0);
  empty_.assign(blocks, 0);
  auto span = [&](int b, int a, int& lo, int& hi) {
    lo = std::max(0, b * kBlockSize - 1);
    hi = std::min(n[a] - 1, b * kBlockSize + kBlockSize + 1);
  };
  for (int bz = 0; bz < counts_[2]; ++bz)
    for (int by = 0; by < counts_[1]; ++by)
      for (int bx = 0; bx < counts_[0]; ++bx) {
        int x0, x1, y0, y1, z0, z1;
        span(bx, 0, x0, x1);
        span(by, 1, y0, y1);
        span(bz, 2, z0, z1);
        int16_t lo = volume.at(x0, y0, z0), hi = lo;
        for (int k = z0; k <= z1; ++k)
          for (int j = y0; j <= y1; ++j) {
            const int16_t* row = volume.data() + volume.index(0, j, k);
            const auto [mn, mx] = std::minmax_element(row + x0, row + x1 + 1);
            lo = std::min(lo, *mn);
            hi = std::max(hi, *mx);
          }
        const std::size_t b = blockIndex({bx, by, bz});
        minimum_[b] = lo;
        maximum_[b] = hi;
      }
}

void EmptySpaceGrid::classify(const TransferFunction& tf, double huMargin) {
  for (std::size_t b = 0; b < empty_.size(); ++b)
    empty_[b] = tf.maxOpacity(minimum_[b] - huMargin, maximum_[b] + huMargin) == 0.0;
}

std::array<int, 3> EmptySpaceGrid::blockOf(double i, double j, double k) const {
  const double x[3] = {i, j, k};
  std::array<int, 3> b;
  for (int a = 0; a < 3; ++a)
    b[a] = std::clamp(static_cast<int>(std::floor(x[a] / kBlockSize)), 0, counts_[a] - 1);
  return b;
}

}  // namespace cardio
