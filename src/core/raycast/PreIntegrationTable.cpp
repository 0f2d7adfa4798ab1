#include "core/raycast/PreIntegrationTable.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace cardio {

namespace {
constexpr int kSubsamples = 8;  // trapezoid steps per table bin for the integral functions
}

PreIntegrationTable::PreIntegrationTable(const TransferFunction& tf, int size, double huMin,
                                         double huMax)
    : size_(size), huMin_(huMin), huMax_(huMax) {
  if (size < 2 || !(huMax > huMin)) throw std::invalid_argument("bad pre-integration range");
  // Integral functions T(h) = int tau dh and K(h) = int c tau dh on a fine grid.
  const int fine = (size - 1) * kSubsamples;
  const double dh = (huMax - huMin) / fine;
  std::vector<double> T(size), K(3 * static_cast<std::size_t>(size));
  double t = 0, k[3] = {0, 0, 0};
  double prevTau = tf.extinction(huMin);
  Rgb prevC = tf.color(huMin);
  for (int f = 0; f <= fine; ++f) {
    if (f > 0) {
      const double hu = huMin + f * dh;
      const double tau = tf.extinction(hu);
      const Rgb c = tf.color(hu);
      t += 0.5 * (tau + prevTau) * dh;
      for (int ch = 0; ch < 3; ++ch) k[ch] += 0.5 * (c[ch] * tau + prevC[ch] * prevTau) * dh;
      prevTau = tau;
      prevC = c;
    }
    if (f % kSubsamples == 0) {
      const int n = f / kSubsamples;
      T[n] = t;
      for (int ch = 0; ch < 3; ++ch) K[3 * n + ch] = k[ch];
    }
  }
  const double binWidth = (huMax - huMin) / (size - 1);
  texels_.resize(4 * static_cast<std::size_t>(size) * size);
  for (int b = 0; b < size; ++b)
    for (int f = 0; f < size; ++f) {
      float* out = &texels_[4 * (static_cast<std::size_t>(b) * size + f)];
      const double dT = T[b] - T[f];
      double tau, c[3];
      if (b == f) {
        const double hu = huMin + f * binWidth;
        tau = tf.extinction(hu);
        const Rgb rgb = tf.color(hu);
        for (int ch = 0; ch < 3; ++ch) c[ch] = rgb[ch];
      } else {
        tau = dT / ((b - f) * binWidth);
        const Rgb mid = tf.color(huMin + 0.5 * (b + f) * binWidth);
        for (int ch = 0; ch < 3; ++ch)
          c[ch] = std::abs(dT) > 1e-12 ? (K[3 * b + ch] - K[3 * f + ch]) / dT : mid[ch];
      }
      for (int ch = 0; ch < 3; ++ch) out[ch] = static_cast<float>(std::clamp(c[ch], 0.0, 1.0));
      out[3] = static_cast<float>(std::max(tau, 0.0));
    }
}

PreIntegrationTable::Segment PreIntegrationTable::segment(double huFront, double huBack,
                                                          double stepMm) const {
  auto coord = [&](double hu, int& lo, double& w) {
    const double x = std::clamp((hu - huMin_) / (huMax_ - huMin_), 0.0, 1.0) * (size_ - 1);
    lo = std::min(static_cast<int>(x), size_ - 2);
    w = x - lo;
  };
  int f0, b0;
  double wf, wb;
  coord(huFront, f0, wf);
  coord(huBack, b0, wb);
  double v[4] = {0, 0, 0, 0};
  for (int db = 0; db < 2; ++db)
    for (int df = 0; df < 2; ++df) {
      const double w = (db ? wb : 1 - wb) * (df ? wf : 1 - wf);
      const float* t = &texels_[4 * (static_cast<std::size_t>(b0 + db) * size_ + f0 + df)];
      for (int ch = 0; ch < 4; ++ch) v[ch] += w * t[ch];
    }
  Segment s;
  s.alpha = -std::expm1(-v[3] * stepMm);
  for (int ch = 0; ch < 3; ++ch) s.color[ch] = v[ch] * s.alpha;
  return s;
}

}  // namespace cardio
