#pragma once
// The sample rate of a device that sends no time stamps, measured from arrival times:
// (n - 1) samples over the time from the first to the last arrival since reset(). Arrivals come
// in bursts (a USB-serial adapter holds bytes up to its latency timer), so the error is about
// one burst period over the measured span: 16 ms over 10 s is 0.16 %.
#include <cstdint>

namespace cardio {

class ArrivalRateEstimator {
 public:
  static constexpr double kMinSpanS = 1.0;  // no estimate before this much signal

  void reset() { count_ = 0; }
  void add(double arrivalS) {
    if (count_++ == 0) firstS_ = arrivalS;
    lastS_ = arrivalS;
  }
  // Samples per second; 0 until kMinSpanS of arrivals have been seen.
  double rateHz() const {
    const double span = lastS_ - firstS_;
    return count_ > 1 && span >= kMinSpanS ? (count_ - 1) / span : 0.0;
  }

 private:
  std::uint64_t count_ = 0;
  double firstS_ = 0, lastS_ = 0;
};

}  // namespace cardio
