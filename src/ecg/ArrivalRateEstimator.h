#pragma once
// The sample rate of a device that sends no time stamps, measured from arrival times: the
// least-squares slope of arrival time against sample number since reset(). Arrivals come in
// bursts (a USB-serial adapter holds bytes up to its latency timer) and a busy reader takes them
// late and then catches up; the fit spreads such a delay over every sample, where a first-to-last
// span would take it whole at either end.
#include <cstdint>

namespace cardio {

class ArrivalRateEstimator {
 public:
  static constexpr double kMinSpanS = 1.0;  // no estimate before this much signal

  void reset() { count_ = 0; }
  void add(double arrivalS) {
    if (count_ == 0) firstS_ = arrivalS, sumI_ = sumT_ = sumII_ = sumIT_ = 0;
    const double i = static_cast<double>(count_++), t = arrivalS - firstS_;
    sumI_ += i, sumT_ += t, sumII_ += i * i, sumIT_ += i * t;
    spanS_ = t;
  }
  // Samples per second; 0 until kMinSpanS of arrivals have been seen.
  double rateHz() const {
    if (count_ < 2 || spanS_ < kMinSpanS) return 0.0;
    const double n = static_cast<double>(count_);
    const double secondsPerSample = (n * sumIT_ - sumI_ * sumT_) / (n * sumII_ - sumI_ * sumI_);
    return secondsPerSample > 0 ? 1.0 / secondsPerSample : 0.0;
  }

 private:
  std::uint64_t count_ = 0;
  double firstS_ = 0, spanS_ = 0;
  double sumI_ = 0, sumT_ = 0, sumII_ = 0, sumIT_ = 0;  // sample number i, time t since the first
};

}  // namespace cardio
