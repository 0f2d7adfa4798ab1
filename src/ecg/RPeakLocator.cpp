#include "ecg/RPeakLocator.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace cardio {
namespace {
constexpr double kBaselineLeadS = 0.2;
constexpr double kMaxHalfWidthS = 0.15;  // the width is looked for no farther out
}  // namespace

RPeakLocator::RPeakLocator(double sampleRateHz, double spanS, double smoothS)
    : spanS_(spanS),
      smoothHalf_(static_cast<std::size_t>(std::floor(smoothS * sampleRateHz / 2))) {}

void RPeakLocator::push(double timeS, double millivolts) {
  samples_.push_back({timeS, millivolts});
  while (samples_.front().t < timeS - spanS_) samples_.pop_front();
}

double RPeakLocator::smoothedDeviation(std::size_t i, double baseline) const {
  // The moving average may reach outside the window, into the samples held around it.
  const std::size_t lo = i >= smoothHalf_ ? i - smoothHalf_ : 0;
  const std::size_t hi = std::min(samples_.size() - 1, i + smoothHalf_);
  double sum = 0;
  for (std::size_t j = lo; j <= hi; ++j) sum += samples_[j].mv;
  return sum / (hi - lo + 1) - baseline;
}

double RPeakLocator::halfWidthS(std::size_t peak, double baseline, double peakDeviation) const {
  const auto above = [&](std::size_t i) {
    return smoothedDeviation(i, baseline) * peakDeviation >= 0.5 * peakDeviation * peakDeviation;
  };
  const double t = samples_[peak].t;
  std::size_t left = peak, right = peak;
  while (left > 0 && t - samples_[left - 1].t <= kMaxHalfWidthS && above(left - 1)) --left;
  while (right + 1 < samples_.size() && samples_[right + 1].t - t <= kMaxHalfWidthS &&
         above(right + 1))
    ++right;
  return samples_[right].t - samples_[left].t;
}

RPeakLocator::Peak RPeakLocator::locate(double fromS, double toS) const {
  const auto first = std::lower_bound(samples_.begin(), samples_.end(), fromS,
                                      [](const Sample& s, double t) { return s.t < t; });
  const auto last = std::upper_bound(samples_.begin(), samples_.end(), toS,
                                     [](double t, const Sample& s) { return t < s.t; });
  if (first >= last) return {toS, 0};
  // The baseline reaches back before the QRS, into the isoelectric P-R segment, so that the
  // QRS samples are a minority of it.
  const auto baseFirst = std::lower_bound(samples_.begin(), samples_.end(), fromS - kBaselineLeadS,
                                          [](const Sample& s, double t) { return s.t < t; });
  std::vector<double> sorted;
  for (auto it = baseFirst; it != last; ++it) sorted.push_back(it->mv);
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const double baseline = sorted[sorted.size() / 2];
  const std::size_t begin = first - samples_.begin(), end = last - samples_.begin();
  double best = -1, bestDeviation = 0;
  std::size_t bestIndex = begin;
  for (std::size_t i = begin; i < end; ++i) {
    const double deviation = smoothedDeviation(i, baseline);
    if (std::abs(deviation) > best) {
      best = std::abs(deviation);
      bestDeviation = deviation;
      bestIndex = i;
    }
  }
  return {samples_[bestIndex].t, halfWidthS(bestIndex, baseline, bestDeviation)};
}

}  // namespace cardio
