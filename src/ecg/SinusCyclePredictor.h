#pragma once
// The next sinus cycle length from the recent ones. Heart-rate variability in sinus rhythm is
// not white: respiration (RSA, ~0.25 Hz) and the baroreflex (Mayer waves, ~0.1 Hz) swing the
// R-R slowly, so at a low heart rate, where a beat spans a large part of a breath, a mean of the
// last cycles lags the swing by several beats. An autoregressive model fitted by least squares
// to the last cycles follows it (x_{n+1} - m = sum_i a_i (x_{n+1-i} - m)). Each prediction of
// both the AR model and the plain mean is scored against the cycle that came, and the one with
// the smaller recent error is used, so that where the R-R is not predictable (atrial
// fibrillation, too few cycles) the mean is what comes out.
#include <cstddef>
#include <deque>
#include <optional>

namespace cardio {

class SinusCyclePredictor {
 public:
  // One sinus cycle, s, in order.
  void add(double cycleS);
  // Forgets every cycle (a new rate).
  void reset();
  // The next cycle expected; the mean of the last 8 while the AR model is not the better one.
  // Throws std::logic_error before the first cycle.
  double predictedS() const;
  std::size_t cycles() const { return cycles_.size(); }
  // Whether the AR model is the one used now.
  bool usingTrend() const;

 private:
  double meanPredictionS() const;
  // Nothing while too few cycles are held or the fit is singular.
  std::optional<double> trendPrediction() const;

  std::deque<double> cycles_;
  std::optional<double> trend_;  // the AR model's prediction of the next cycle (fitted once)
  double meanError_ = 0, trendError_ = 0;  // exponentially weighted squared errors
  std::size_t scored_ = 0;                 // predictions of the trend model scored
};

}  // namespace cardio
