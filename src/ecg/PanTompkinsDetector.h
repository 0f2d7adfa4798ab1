#pragma once
// Pan & Tompkins, "A real-time QRS detection algorithm", IEEE TBME 32(3), 1985, streaming:
// band-pass 5-15 Hz (two second-order Butterworth sections, designed for the sample rate in
// place of the paper's integer filters at 200 Hz), five-point derivative, squaring, 150 ms
// moving-window integration; adaptive signal and noise peak levels SPKI / NPKI with
// THRESHOLD I1 = NPKI + (SPKI - NPKI) / 4 (halved while the R-R is irregular); search-back for
// a missed beat at 166 % of the average R-R with THRESHOLD I2 = I1 / 2; T-wave discrimination
// (a peak within 360 ms of a QRS with less than half its maximal slope is a T wave). The R
// time is the raw peak inside the integrated QRS; the first two seconds train the levels.
#include <deque>
#include <vector>

#include "ecg/BeatDetector.h"
#include "ecg/RPeakLocator.h"

namespace cardio {

class PanTompkinsDetector : public BeatDetector {
 public:
  // Throws std::invalid_argument for a sample rate below 50 Hz (the band-pass needs 15 Hz).
  explicit PanTompkinsDetector(double sampleRateHz);

  void push(double timeS, double millivolts, std::vector<DetectedBeat>& beats) override;
  std::string name() const override { return "pan-tompkins"; }

 private:
  struct Biquad {
    double b0, b1, b2, a1, a2;
    double x1 = 0, x2 = 0, y1 = 0, y2 = 0;
    double step(double x);
  };
  struct Integrated {  // one sample after the moving-window integrator
    double t, mwi, slope;
  };
  struct Peak {
    double t, value, slope;
  };

  Integrated filter(double timeS, double millivolts);
  void findPeak(const Integrated& s, double nowS, std::vector<DetectedBeat>& beats);
  void classify(const Peak& p, double nowS, std::vector<DetectedBeat>& beats);
  void searchBack(double sampleS, double nowS, std::vector<DetectedBeat>& beats);
  void acceptQrs(const Peak& p, double nowS, std::vector<DetectedBeat>& beats);
  double maxSlope(double fromS, double toS) const;
  double thresholdI1() const;
  double rrAverage2() const;

  double rate_;
  Biquad highPass_, lowPass_;
  double bp_[5] = {};           // the last band-passed samples, newest first
  std::deque<double> squares_;  // the integration window
  double squareSum_ = 0;
  std::deque<std::pair<double, double>> slopes_;  // (t, |derivative|), the last 2 s
  RPeakLocator locator_;

  std::vector<Integrated> learning_;
  bool learnt_ = false;
  double previousMwi_ = 0;
  bool rising_ = false;
  Peak candidate_{0, 0, 0};

  double spki_ = 0, npki_ = 0;
  double lastQrsPeakS_ = -1e300, lastQrsSlope_ = 0, lastRS_ = -1e300;
  double searchFromS_ = -1e300;  // the search-back clock: the last QRS, or the last halving
  bool haveSearchBack_ = false;
  Peak searchBack_{0, 0, 0};  // the largest noise peak since the last QRS
  std::deque<double> rr1_, rr2_;
  bool irregular_ = false;
};

}  // namespace cardio
