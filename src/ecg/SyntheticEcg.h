#pragma once
// ECGSYN: the dynamical ECG model of McSharry et al., "A dynamical model for generating
// synthetic electrocardiogram signals", IEEE TBME 50(3), 2003. A point (x, y, z) circles a
// limit cycle at omega(t) = 2 pi / RR(t) (eq. 3); five Gaussian events P, Q, R, S, T push z up
// or down as the phase theta passes them; z, scaled to millivolts, is the ECG. The RR tachogram
// has the paper's bimodal spectrum (Mayer waves ~0.1 Hz, RSA ~0.25 Hz). Added here: premature
// ventricular beats and exact R-peak times, the ground truth for detectors and gating.
#include <cstdint>
#include <string>

#include "ecg/EcgSignal.h"

namespace cardio {

struct SyntheticEcgOptions {
  double hr = 72.0;        // mean heart rate, bpm
  double hrStd = 1.0;      // standard deviation of the heart rate, bpm
  double lfhf = 0.5;       // LF/HF power ratio of the RR tachogram
  double rate = 500.0;     // output sample rate, Hz
  double duration = 30.0;  // s
  double noise = 0.01;     // standard deviation of additive white measurement noise, mV
  double wander = 0.05;    // amplitude of the respiratory baseline sway seen in the output, mV
  double pvc = 0.0;        // fraction of beats that are premature ventricular beats, 0..0.5
  double amplitude = 1.2;  // R-peak height of a normal beat above the baseline, mV
  std::uint64_t seed = 1;
  // Atrial fibrillation: no P wave, and each sinus R-R drawn on its own (coefficient of
  // variation 20 %, floor 0.3 s; MIT-BIH AF episodes have 15-32 %) instead of the tachogram.
  bool af = false;
  // A sustained heart-rate step: from `stepAt` s on the mean rate is `stepHr` bpm (0: none).
  double stepHr = 0.0;
  double stepAt = 0.0;

  // Parses `synthetic:hr=72,duration=60,...` (the "synthetic:" prefix is optional). Keys: hr,
  // hrstd, lfhf, rate, duration, noise, wander, pvc, amplitude, seed, af (0 or 1), stephr,
  // stepat. Throws
  // std::invalid_argument naming the key for an unknown key, a bad value or one out of range.
  static SyntheticEcgOptions parse(const std::string& source);
  // Throws std::invalid_argument naming the key of the first value out of range.
  void validate() const;
  // The canonical `synthetic:...` text of these options, used as EcgSignal::source.
  std::string toSource() const;
};

class SyntheticEcg {
 public:
  explicit SyntheticEcg(const SyntheticEcgOptions& options);  // validates
  // The signal, with the true R-peak times (phase theta crossing theta_R = 0, refined to the
  // sample of the largest noise-free amplitude within the QRS) and which of them are PVCs.
  // Identical output for the same options, seed included.
  EcgSignal generate() const;
  const SyntheticEcgOptions& options() const { return options_; }

 private:
  SyntheticEcgOptions options_;
};

}  // namespace cardio
