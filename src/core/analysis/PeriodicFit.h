#pragma once
// A smooth periodic curve through samples over one cardiac cycle: the least-squares Fourier
// series v(t) = a0 + sum_{h=1..H} (a_h cos 2 pi h t + b_h sin 2 pi h t), t in [0, 1) of R-R,
// with H = min(kMaxHarmonics, (N - 1) / 2) for N samples (interpolating when 2H + 1 = N).
#include <vector>

namespace cardio {

class PeriodicFit {
 public:
  static constexpr int kMaxHarmonics = 3;

  // Throws std::invalid_argument for fewer than 3 samples or mismatched lengths.
  PeriodicFit(const std::vector<double>& t, const std::vector<double>& values);

  int harmonics() const { return harmonics_; }
  double operator()(double t) const;
  // Extremes of the curve over one cycle (sampled at kDenseSamples points).
  double minimum() const { return minimum_; }
  double maximum() const { return maximum_; }
  double minimumAt() const { return minimumAt_; }
  double maximumAt() const { return maximumAt_; }

  static constexpr int kDenseSamples = 2000;

 private:
  int harmonics_;
  std::vector<double> coefficients_;  // a0, a1, b1, a2, b2, ...
  double minimum_, maximum_, minimumAt_, maximumAt_;
};

}  // namespace cardio
