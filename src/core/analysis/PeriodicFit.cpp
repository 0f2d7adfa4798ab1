#include "core/analysis/PeriodicFit.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace cardio {

namespace {

constexpr double kTwoPi = 6.283185307179586;

std::vector<double> basis(double t, int harmonics) {
  std::vector<double> b{1.0};
  for (int h = 1; h <= harmonics; ++h) {
    b.push_back(std::cos(kTwoPi * h * t));
    b.push_back(std::sin(kTwoPi * h * t));
  }
  return b;
}

// Solves the normal equations A x = r by Gaussian elimination with partial pivoting.
std::vector<double> solve(std::vector<std::vector<double>> A, std::vector<double> r) {
  const std::size_t n = r.size();
  for (std::size_t c = 0; c < n; ++c) {
    std::size_t p = c;
    for (std::size_t i = c + 1; i < n; ++i)
      if (std::abs(A[i][c]) > std::abs(A[p][c])) p = i;
    if (std::abs(A[p][c]) < 1e-12)
      throw std::invalid_argument("periodic fit: the sample times do not determine the curve");
    std::swap(A[c], A[p]);
    std::swap(r[c], r[p]);
    for (std::size_t i = c + 1; i < n; ++i) {
      const double f = A[i][c] / A[c][c];
      for (std::size_t j = c; j < n; ++j) A[i][j] -= f * A[c][j];
      r[i] -= f * r[c];
    }
  }
  std::vector<double> x(n);
  for (std::size_t i = n; i-- > 0;) {
    double s = r[i];
    for (std::size_t j = i + 1; j < n; ++j) s -= A[i][j] * x[j];
    x[i] = s / A[i][i];
  }
  return x;
}

}  // namespace

PeriodicFit::PeriodicFit(const std::vector<double>& t, const std::vector<double>& values) {
  if (t.size() != values.size() || t.size() < 3)
    throw std::invalid_argument("periodic fit: needs at least 3 samples, one value per time");
  harmonics_ = std::min(kMaxHarmonics, static_cast<int>(t.size() - 1) / 2);
  const std::size_t n = 2 * harmonics_ + 1;
  std::vector<std::vector<double>> A(n, std::vector<double>(n, 0.0));
  std::vector<double> r(n, 0.0);
  for (std::size_t s = 0; s < t.size(); ++s) {
    const std::vector<double> b = basis(t[s], harmonics_);
    for (std::size_t i = 0; i < n; ++i) {
      r[i] += b[i] * values[s];
      for (std::size_t j = 0; j < n; ++j) A[i][j] += b[i] * b[j];
    }
  }
  coefficients_ = solve(A, r);
  minimum_ = maximum_ = (*this)(0);
  minimumAt_ = maximumAt_ = 0;
  for (int k = 1; k < kDenseSamples; ++k) {
    const double x = static_cast<double>(k) / kDenseSamples, v = (*this)(x);
    if (v < minimum_) minimum_ = v, minimumAt_ = x;
    if (v > maximum_) maximum_ = v, maximumAt_ = x;
  }
}

double PeriodicFit::operator()(double t) const {
  const std::vector<double> b = basis(t, harmonics_);
  double v = 0;
  for (std::size_t i = 0; i < b.size(); ++i) v += coefficients_[i] * b[i];
  return v;
}

}  // namespace cardio
