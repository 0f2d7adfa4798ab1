#pragma once
// The gating of a live display (paper sec. 3.7): each frame the render thread drains the
// source's queue into an R-peak detector and the GatingClock, then asks which cardiac time the
// frame shows at the instant it will be on screen. When the source stalls, disconnects or stops
// delivering R peaks, the display runs free at the last heart rate from where it was (no jump)
// and says why; when R peaks come again (two, for an R-R) gating resumes with a fresh detector
// and clock (the filters and the R-R history of before the gap would mislead both). Keeps the
// last seconds of signal, R marks and shown phases for the viewer's strip chart. No GL: the
// caller measures its frames and passes every time in (EcgSource::nowS(), steady_clock).
#include <cmath>
#include <cstddef>
#include <deque>
#include <memory>
#include <string>

#include "ecg/BeatDetector.h"
#include "ecg/EcgSource.h"
#include "ecg/GatingClock.h"

namespace cardio {

struct LiveGatingOptions {
  GatingClockOptions clock;
  std::string detector = "paper";    // makeBeatDetector's names
  double fallbackHeartRateBpm = 60;  // the free run's rate before any R-R was measured
  double silentAfterS = 0.5;         // no sample for this long: the source counts as stalled
  double missedCycles = 2.5;         // no R for this many R-R: gating gives way
  double historyS = 5;               // what the strip chart keeps
};

// One entry of the strip chart's history.
struct StripPoint {
  double timeS = 0;
  double value = 0;    // mV (samples) or the shown R-R share (frames)
  bool gated = false;  // frames: shown gated (true) or free-running
};

class LiveGating {
 public:
  // The source must outlive this. Throws std::invalid_argument for a bad detector name or
  // clock option.
  LiveGating(EcgSource& source, const LiveGatingOptions& options);

  // Starts the source when it is idle: when the display starts (after its calibration), so
  // that a recording or a fault plan plays from the first frame on.
  void start();

  // Drains the queue up to `nowS` into the detector and the clock, and decides whether the
  // display is gated or running free.
  void poll(double nowS);
  // What a frame on screen at `presentS`, started at `nowS` after poll(nowS) (NaN: at presentS),
  // shows (gated or free-running); recorded in the history.
  GatedFrame present(double presentS, double nowS = std::nan(""));

  bool gated() const { return gated_; }
  // Why the display runs free ("" while gated).
  const std::string& freeRunReason() const { return reason_; }
  // The R-R in use (gated), or the free run's.
  double intervalS() const;
  double heartRateBpm() const { return 60 / intervalS(); }
  // The per-phase budget dt = dT / N.
  double phaseBudgetS() const { return intervalS() / options_.clock.phases; }
  std::size_t beats() const { return beats_; }
  // 60 / the mean R-R between consecutive detected beats so far (gaps excluded); 0 before one.
  double meanHeartRateBpm() const { return rrCount_ ? 60 * rrCount_ / rrSumS_ : 0; }
  std::size_t framesGated() const { return framesGated_; }
  std::size_t framesFree() const { return framesFree_; }
  // Times gating gave way to the free run, and times it came back.
  std::size_t fallbacks() const { return fallbacks_; }
  std::size_t resumes() const { return resumes_; }
  const LiveGatingOptions& options() const { return options_; }
  const EcgSource& source() const { return source_; }

  const std::deque<StripPoint>& samples() const { return samples_; }
  const std::deque<double>& rTimes() const { return rTimes_; }
  const std::deque<StripPoint>& shown() const { return shown_; }

 private:
  void restart();
  void feed(const EcgReading& reading);
  void onBeat(const DetectedBeat& beat);
  // "" when the clock may gate at `nowS`, else the reason it may not.
  std::string problemAt(double nowS) const;
  void runFree(const std::string& reason);
  GatedFrame freeFrame(double presentS) const;
  void trim(double nowS);

  EcgSource& source_;
  LiveGatingOptions options_;
  std::unique_ptr<BeatDetector> detector_;
  std::unique_ptr<GatingClock> clock_;
  double detectorRateHz_ = 0;
  bool gated_ = false;
  std::string reason_;
  double lastSampleS_ = -1e300;  // arrival (render clock) of the last sample
  double lastRS_ = -1e300;       // the last detected R (-1e300: none since the restart)
  double rrSumS_ = 0;
  std::size_t rrCount_ = 0;
  std::size_t beats_ = 0, framesGated_ = 0, framesFree_ = 0, fallbacks_ = 0, resumes_ = 0;
  // The free run: position anchorPosition_ at anchorS_, one cycle per freeIntervalS_.
  double anchorS_ = 0, anchorPosition_ = 0, freeIntervalS_ = 1;
  double lastPosition_ = 0, lastPresentS_ = 0;
  std::deque<StripPoint> samples_, shown_;
  std::deque<double> rTimes_;
};

}  // namespace cardio
