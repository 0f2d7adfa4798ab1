#include "ecg/SinusCyclePredictor.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace cardio {
namespace {

constexpr std::size_t kMeanCycles = 8;  // the plain mean (issue 9: best on PVC-rich rhythms)
constexpr std::size_t kOrder = 4;       // two spectral peaks: two complex pole pairs
constexpr std::size_t kFitCycles = 32;  // cycles the AR model is fitted to
constexpr std::size_t kMinFitCycles = 10;
constexpr std::size_t kMinScored = 4;  // trend predictions scored before it may be used
constexpr double kErrorMemory = 0.15;  // weight of the newest error in the running errors
constexpr double kRidge = 1e-3;        // relative Tikhonov term: a near-constant R-R fits 0

// Solves the kOrder x kOrder system a x = b by Gaussian elimination with partial pivoting.
bool solve(std::array<std::array<double, kOrder>, kOrder> a, std::array<double, kOrder> b,
           std::array<double, kOrder>& x) {
  for (std::size_t c = 0; c < kOrder; ++c) {
    std::size_t pivot = c;
    for (std::size_t r = c + 1; r < kOrder; ++r)
      if (std::abs(a[r][c]) > std::abs(a[pivot][c])) pivot = r;
    if (!(std::abs(a[pivot][c]) > 1e-300)) return false;
    std::swap(a[c], a[pivot]);
    std::swap(b[c], b[pivot]);
    for (std::size_t r = c + 1; r < kOrder; ++r) {
      const double f = a[r][c] / a[c][c];
      for (std::size_t k = c; k < kOrder; ++k) a[r][k] -= f * a[c][k];
      b[r] -= f * b[c];
    }
  }
  for (std::size_t c = kOrder; c-- > 0;) {
    double sum = b[c];
    for (std::size_t k = c + 1; k < kOrder; ++k) sum -= a[c][k] * x[k];
    x[c] = sum / a[c][c];
  }
  return true;
}

}  // namespace

void SinusCyclePredictor::reset() {
  cycles_.clear();
  trend_.reset();
  meanError_ = trendError_ = 0;
  scored_ = 0;
}

double SinusCyclePredictor::meanPredictionS() const {
  if (cycles_.empty()) throw std::logic_error("sinus cycle predictor: no cycle yet");
  const std::size_t n = std::min(kMeanCycles, cycles_.size());
  return std::accumulate(cycles_.end() - n, cycles_.end(), 0.0) / n;
}

std::optional<double> SinusCyclePredictor::trendPrediction() const {
  if (cycles_.size() < kMinFitCycles) return std::nullopt;
  const std::size_t n = std::min(kFitCycles, cycles_.size());
  const auto first = cycles_.end() - n;
  const double mean = std::accumulate(first, cycles_.end(), 0.0) / n;
  std::array<std::array<double, kOrder>, kOrder> normal{};
  std::array<double, kOrder> rhs{}, a{};
  double energy = 0;
  for (std::size_t t = kOrder; t < n; ++t) {  // x_t from x_{t-1} .. x_{t-kOrder}
    const double y = first[t] - mean;
    energy += y * y;
    for (std::size_t i = 0; i < kOrder; ++i) {
      const double xi = first[t - 1 - i] - mean;
      rhs[i] += xi * y;
      for (std::size_t k = 0; k < kOrder; ++k) normal[i][k] += xi * (first[t - 1 - k] - mean);
    }
  }
  for (std::size_t i = 0; i < kOrder; ++i) normal[i][i] += kRidge * energy + 1e-18;
  if (!solve(normal, rhs, a)) return std::nullopt;
  double next = mean;
  for (std::size_t i = 0; i < kOrder; ++i) next += a[i] * (cycles_[cycles_.size() - 1 - i] - mean);
  if (!std::isfinite(next)) return std::nullopt;
  // Never further from the mean than the cycles held have been.
  const auto [lo, hi] = std::minmax_element(first, cycles_.end());
  return std::clamp(next, *lo, *hi);
}

bool SinusCyclePredictor::usingTrend() const {
  return trend_ && scored_ >= kMinScored && trendError_ < meanError_;
}

double SinusCyclePredictor::predictedS() const {
  return usingTrend() ? *trend_ : meanPredictionS();
}

void SinusCyclePredictor::add(double cycleS) {
  // Both models are scored on the same cycles, from the first the AR model can predict.
  if (trend_) {
    const double meanError = meanPredictionS() - cycleS, trendError = *trend_ - cycleS;
    const double w = scored_ == 0 ? 1.0 : kErrorMemory;
    meanError_ += w * (meanError * meanError - meanError_);
    trendError_ += w * (trendError * trendError - trendError_);
    ++scored_;
  }
  cycles_.push_back(cycleS);
  if (cycles_.size() > kFitCycles) cycles_.pop_front();
  trend_ = trendPrediction();
}

}  // namespace cardio
