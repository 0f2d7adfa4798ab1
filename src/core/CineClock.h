#pragma once
// Free-running cine clock: plays the phases of one R-R interval over and over at a heart rate,
// the way the workstation shows a 4D series when no ECG drives it. Every query takes the time
// explicitly (std::chrono::steady_clock), so the clock runs under a simulated time in tests.
#include <chrono>
#include <cstddef>
#include <vector>

namespace cardio {

class CineClock {
 public:
  using Clock = std::chrono::steady_clock;

  // `phasePercent`: each phase's position in the R-R interval, ascending in [0, 100) (as
  // PhaseSeries holds them). Cardiac time 0 at `start`. Throws std::invalid_argument on an
  // empty or unordered list or a heart rate that is not positive.
  CineClock(std::vector<double> phasePercent, double heartRateBpm, Clock::time_point start);

  // Position in the R-R interval at time t, in [0, 1).
  double cardiacFraction(Clock::time_point t) const;
  double cardiacTimeMs(Clock::time_point t) const { return cardiacFraction(t) * rrIntervalMs(); }
  // The phase shown at time t: the last one whose R-R position is at or before the cardiac
  // time (before the first phase's position, the previous cycle's last phase).
  std::size_t phaseIndex(Clock::time_point t) const;

  // Freeze and restart the beat; the cardiac time does not jump either way.
  void pause(Clock::time_point t);
  void resume(Clock::time_point t);
  bool paused() const { return paused_; }
  // While paused: move to the phase `delta` phases on from the one shown (wrapping).
  void stepPhase(int delta);

  // Changes the cine rate from time t on, keeping the cardiac time at t.
  void setHeartRate(double bpm, Clock::time_point t);
  double heartRateBpm() const { return heartRateBpm_; }
  double rrIntervalMs() const { return 60000.0 / heartRateBpm_; }
  std::size_t phaseCount() const { return phasePercent_.size(); }
  double phasePercent(std::size_t k) const { return phasePercent_.at(k); }

 private:
  std::size_t phaseAt(double fraction) const;
  void reanchor(Clock::time_point t);

  std::vector<double> phasePercent_;
  double heartRateBpm_;
  Clock::time_point anchor_;  // the time at which the cardiac fraction was anchorFraction_
  double anchorFraction_ = 0.0;
  bool paused_ = false;
};

}  // namespace cardio
