#include "ecg/SyntheticEcg.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "core/KeyValueList.h"

namespace cardio {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2 * kPi;

// The paper's Table 1, in the order P, Q, R, S, T.
constexpr std::array<double, 5> kTheta{-kPi / 3, -kPi / 12, 0.0, kPi / 12, kPi / 2};
constexpr std::array<double, 5> kA{1.2, -5.0, 30.0, -7.5, 0.75};
constexpr std::array<double, 5> kB{0.25, 0.1, 0.1, 0.1, 0.4};
enum Wave { P, Q, R, S, T };

// RR tachogram spectrum (sec. II-B): Gaussians at the Mayer-wave and RSA frequencies. The
// respiratory baseline sway z0 runs at the RSA frequency.
constexpr double kMayerHz = 0.1;
constexpr double kRsaHz = 0.25;
constexpr double kSpectrumStdHz = 0.01;

// Premature ventricular beats (not in the paper): the ventricle fires early, without an atrial
// P wave, and conducts slowly (wide QRS, discordant T); the sinus node keeps its rhythm, so the
// PVC's neighbours are two sinus R-R apart (full compensatory pause).
constexpr double kPvcCoupling = 0.6;  // R-R before the PVC, fraction of the sinus R-R
constexpr double kPvcWidening = 2.5;  // Q, R, S Gaussians this much wider in phase
constexpr double kPvcGain = 1.3;      // R height relative to a normal beat
constexpr double kPvcTGain = -1.5;    // inverted, larger T wave

// Atrial fibrillation (not in the paper): the ventricles answer an irregular atrial storm, so
// each R-R is drawn independently around the mean, never shorter than the AV node allows.
constexpr double kAfRrCv = 0.2;
constexpr double kAfRrFloorS = 0.3;

constexpr double kMinInternalRateHz = 1000;  // RK4 step: >= 12 steps per R-wave width b_R
constexpr double kMaxSamples = 2e7;

// Uniform doubles from the 53 high bits: the same sequence on every platform for a seed
// (std::uniform_real_distribution and std::normal_distribution are implementation-defined).
class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}
  double uniform() { return (engine_() >> 11) * 0x1.0p-53; }
  double normal() {  // Box-Muller
    const double u = 1.0 - uniform();
    return std::sqrt(-2.0 * std::log(u)) * std::cos(kTwoPi * uniform());
  }

 private:
  std::mt19937_64 engine_;
};

double gaussianDensity(double f, double mean) {
  const double d = (f - mean) / kSpectrumStdHz;
  return std::exp(-0.5 * d * d) / (std::sqrt(kTwoPi) * kSpectrumStdHz);
}

// RR(t) in seconds by the paper's spectral synthesis (sec. II-B; ECGSYN's rrprocess at 1 Hz
// over n s), kept as its sum of cosines so it can be read at any beat time.
class Tachogram {
 public:
  Tachogram(const SyntheticEcgOptions& o, double spanS, Random& random)
      : mean_(60.0 / o.hr),
        stepMean_(o.stepHr > 0 ? 60.0 / o.stepHr : mean_),
        stepAt_(o.stepHr > 0 ? o.stepAt : spanS) {
    int n = 256;  // >= 256 s keeps the 0.01 Hz spectral peaks resolved
    while (n < spanS) n *= 2;
    const double peak = std::max(o.lfhf, 1.0) * gaussianDensity(kRsaHz, kRsaHz);
    double variance = 0;
    for (int j = 1; j < n / 2; ++j) {
      const double f = static_cast<double>(j) / n;
      const double power = o.lfhf * gaussianDensity(f, kMayerHz) + gaussianDensity(f, kRsaHz);
      const double phase = kTwoPi * random.uniform();
      if (power < 1e-12 * peak) continue;  // far outside both peaks: nothing to add
      terms_.push_back({kTwoPi * f, std::sqrt(power), phase});
      variance += power / 2;
    }
    // Scale to the requested RR standard deviation: sd(RR) = 60 sd(HR) / HR^2.
    const double rrStd = 60.0 * o.hrStd / (o.hr * o.hr);
    for (Term& term : terms_) term.amplitude *= rrStd / std::sqrt(variance);
  }

  double meanS() const { return mean_; }
  double meanAt(double t) const { return t < stepAt_ ? mean_ : stepMean_; }
  double at(double t) const {
    double variation = 0;
    for (const Term& term : terms_)
      variation += term.amplitude * std::cos(term.omega * t + term.phase);
    // After a rate step the same heart-rate spread: sd(RR) goes as RR^2 (1 without a step).
    const double scale = meanAt(t) / mean_;
    return meanAt(t) + variation * scale * scale;
  }

 private:
  struct Term {
    double omega, amplitude, phase;
  };
  double mean_, stepMean_, stepAt_;
  std::vector<Term> terms_;
};

// One AF ventricular interval: normal around the mean R-R, cut at the floor.
double afInterval(double meanS, Random& random) {
  return std::max(kAfRrFloorS, meanS * (1.0 + kAfRrCv * random.normal()));
}

// The R-peak times the trajectory is steered to: omega is constant between two R peaks, so
// theta passes 0 at each of them (as ECGSYN's piecewise-constant rrn) and pi half way.
class BeatSchedule {
 public:
  struct Phase {
    double omega;  // rad/s
    bool pvc;      // the waves at this time belong to a PVC
  };

  BeatSchedule(double firstR, double endS, const Tachogram& tachogram, double pvcFraction, bool af,
               Random& random)
      : meanS_(tachogram.meanS()) {
    // Markov chain: after a normal beat the next is a PVC with probability q, after a PVC it
    // is normal, so the PVC fraction is q / (1 + q).
    const double q = pvcFraction / (1.0 - pvcFraction);
    double sinus = meanS_;
    bool nextPvc = false;
    for (double r = firstR; r <= endS;) {
      Beat beat{r, 0.0, nextPvc};
      if (beat.pvc) {
        beat.interval = (2.0 - kPvcCoupling) * sinus;
        nextPvc = false;
      } else {
        // Warm-up beats stay regular, as they calibrate the amplitude.
        sinus = af && r >= 0 ? afInterval(tachogram.meanAt(r), random) : tachogram.at(r);
        // Warm-up beats before t = 0 stay normal: they calibrate the amplitude.
        nextPvc = q > 0 && r >= 0 && random.uniform() < q;
        beat.interval = nextPvc ? kPvcCoupling * sinus : sinus;
      }
      beats_.push_back(beat);
      r += beat.interval;
    }
  }

  Phase at(double t) const {
    const auto after = std::upper_bound(beats_.begin(), beats_.end(), t,
                                        [](double time, const Beat& b) { return time < b.r; });
    if (after == beats_.begin()) return {kTwoPi / meanS_, beats_.front().pvc};
    const Beat& beat = *(after - 1);
    const bool nextBeatsWaves = t >= beat.r + beat.interval / 2 && after != beats_.end();
    return {kTwoPi / beat.interval, nextBeatsWaves ? after->pvc : beat.pvc};
  }

 private:
  struct Beat {
    double r;         // R-peak time, s
    double interval;  // R-R to the next beat, s
    bool pvc;
  };
  double meanS_;
  std::vector<Beat> beats_;
};

struct Waves {
  std::array<double, 5> theta, a, b;
};

// The paper's heart-rate scaling (sec. II-A; ECGSYN): with alpha = sqrt(hr / 60), b_i *= alpha,
// theta_Q, theta_S *= alpha and theta_P, theta_T *= sqrt(alpha), so the waves keep their
// durations in time as the cycle shortens.
Waves normalWaves(double hr) {
  const double alpha = std::sqrt(hr / 60.0);
  const std::array<double, 5> thetaScale{std::sqrt(alpha), alpha, 1.0, alpha, std::sqrt(alpha)};
  Waves w{kTheta, kA, kB};
  for (int i = 0; i < 5; ++i) {
    w.theta[i] *= thetaScale[i];
    w.b[i] *= alpha;
  }
  return w;
}

// A wave's z excursion grows as a b^2, so a wider QRS gets a / widening^2.
Waves pvcWaves(const Waves& normal) {
  Waves w = normal;
  w.a[P] = 0;
  for (int i : {Q, R, S}) {
    w.b[i] *= kPvcWidening;
    w.a[i] *= kPvcGain / (kPvcWidening * kPvcWidening);
  }
  w.a[T] *= kPvcTGain;
  return w;
}

struct State {
  double x, y, z;
};

State operator+(const State& s, const State& d) { return {s.x + d.x, s.y + d.y, s.z + d.z}; }
State operator*(double k, const State& s) { return {k * s.x, k * s.y, k * s.z}; }

// The paper's eq. (3). The event term is scaled by omega / omega_mean (1 at the mean rate, the
// paper exactly) so a wave keeps its area when omega switches under it, at the R peak of a
// premature beat. The baseline z0 is added afterwards: z is linear in z0 (see generate()).
class Model {
 public:
  Model(const BeatSchedule& schedule, double hr, bool af)
      : schedule_(schedule),
        normal_(normalWaves(hr)),
        pvc_(pvcWaves(normal_)),
        omegaMean_(kTwoPi * hr / 60.0) {
    if (af) normal_.a[P] = 0;  // the atria fibrillate: no organised P wave
  }

  State derivative(double t, const State& s) const {
    const BeatSchedule::Phase phase = schedule_.at(t);
    const Waves& w = phase.pvc ? pvc_ : normal_;
    const double theta = std::atan2(s.y, s.x);
    const double alpha = 1.0 - std::sqrt(s.x * s.x + s.y * s.y);  // pulls back to radius 1
    double events = 0;
    for (int i = 0; i < 5; ++i) {
      double d = theta - w.theta[i];  // delta theta_i, wrapped to [-pi, pi)
      if (d < -kPi) d += kTwoPi;
      if (d >= kPi) d -= kTwoPi;
      if (std::abs(d) < 6 * w.b[i])
        events -= w.a[i] * d * std::exp(-0.5 * d * d / (w.b[i] * w.b[i]));
    }
    return {alpha * s.x - phase.omega * s.y, alpha * s.y + phase.omega * s.x,
            phase.omega / omegaMean_ * events - s.z};
  }

  // Largest distance in phase from theta_R = 0 still inside a QRS: theta_S.
  double qrsHalfWidthRad() const { return normal_.theta[S]; }

 private:
  const BeatSchedule& schedule_;
  Waves normal_, pvc_;
  double omegaMean_;
};

struct Trajectory {
  std::vector<double> z;                // at the output rate, from tStart
  std::vector<double> rCrossingTimesS;  // theta passing theta_R = 0 upwards
};

// Fixed-step RK4 at `substeps` steps per output sample, from theta = -pi (mid-diastole).
Trajectory integrate(const Model& model, double tStart, double rateHz, int substeps,
                     std::size_t samples) {
  const double dt = 1.0 / (rateHz * substeps);
  Trajectory out;
  out.z.reserve(samples);
  State s{-1.0, 0.0, 0.0};
  double thetaBefore = kPi;
  const std::size_t steps = (samples - 1) * substeps;
  for (std::size_t step = 0;; ++step) {
    const double t = tStart + step * dt;
    const double theta = std::atan2(s.y, s.x);
    // Upward through 0, not the wrap from +pi to -pi.
    if (thetaBefore < 0 && theta >= 0 && thetaBefore > -kPi / 2)
      out.rCrossingTimesS.push_back(t - dt * theta / (theta - thetaBefore));
    thetaBefore = theta;
    if (step % substeps == 0) out.z.push_back(s.z);
    if (step == steps) break;
    const State k1 = model.derivative(t, s);
    const State k2 = model.derivative(t + dt / 2, s + (dt / 2) * k1);
    const State k3 = model.derivative(t + dt / 2, s + (dt / 2) * k2);
    const State k4 = model.derivative(t + dt, s + dt * k3);
    s = s + (dt / 6) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  return out;
}

// Index (into z) of the largest value within halfWidth samples of `centre`.
std::size_t peakIndex(const std::vector<double>& z, double centre, double halfWidth) {
  const auto lo = static_cast<std::size_t>(std::ceil(centre - halfWidth));
  const auto hi = static_cast<std::size_t>(std::floor(centre + halfWidth));
  return std::max_element(z.begin() + lo, z.begin() + hi + 1) - z.begin();
}

struct RPeaks {
  std::vector<double> timesS;
  std::vector<bool> pvc;
  double calibration = 0;  // z at the R peak of the last warm-up beat
};

// Each theta_R crossing refined to the largest z within its QRS (theta_R +- theta_S at the
// mean rate, at least one sample). Beats whose whole QRS lies in the signal are reported; the
// last one before t = 0, settled and always normal, calibrates the amplitude.
RPeaks findRPeaks(const Trajectory& trajectory, const BeatSchedule& schedule, const Model& model,
                  double rateHz, double meanRrS, std::size_t warmup) {
  const double halfWidth = std::max(1.0, model.qrsHalfWidthRad() / kTwoPi * meanRrS * rateHz);
  const double last = trajectory.z.size() - 1.0;
  RPeaks peaks;
  for (const double t : trajectory.rCrossingTimesS) {
    const double centre = t * rateHz + warmup;
    if (centre + halfWidth < warmup) {
      peaks.calibration = trajectory.z[peakIndex(trajectory.z, centre, halfWidth)];
    } else if (centre - halfWidth >= warmup && centre + halfWidth <= last) {
      const std::size_t peak = peakIndex(trajectory.z, centre, halfWidth);
      peaks.timesS.push_back(static_cast<double>(peak - warmup) / rateHz);
      peaks.pvc.push_back(schedule.at(t).pvc);
    }
  }
  return peaks;
}

std::string number(double v) {
  std::ostringstream s;
  s.precision(15);
  s << v;
  return s.str();
}

void require(bool ok, const std::string& key, const std::string& range, double value) {
  if (!ok)
    throw std::invalid_argument("synthetic ECG: " + key + " must be " + range + ", got " +
                                number(value));
}

}  // namespace

SyntheticEcgOptions SyntheticEcgOptions::parse(const std::string& source) {
  const std::string prefix = "synthetic:";
  const std::string text = source.rfind(prefix, 0) == 0 ? source.substr(prefix.size()) : source;
  const KeyValueList kv(text,
                        {"hr", "hrstd", "lfhf", "rate", "duration", "noise", "wander", "pvc",
                         "amplitude", "seed", "af", "stephr", "stepat"},
                        "synthetic ECG");
  SyntheticEcgOptions o;
  o.hr = kv.number("hr", o.hr);
  o.hrStd = kv.number("hrstd", o.hrStd);
  o.lfhf = kv.number("lfhf", o.lfhf);
  o.rate = kv.number("rate", o.rate);
  o.duration = kv.number("duration", o.duration);
  o.noise = kv.number("noise", o.noise);
  o.wander = kv.number("wander", o.wander);
  o.pvc = kv.number("pvc", o.pvc);
  o.amplitude = kv.number("amplitude", o.amplitude);
  const int seed = kv.integer("seed", static_cast<int>(o.seed));
  require(seed >= 0, "seed", "a non-negative integer", seed);
  o.seed = static_cast<std::uint64_t>(seed);
  const int af = kv.integer("af", 0);
  require(af == 0 || af == 1, "af", "0 or 1", af);
  o.af = af == 1;
  o.stepHr = kv.number("stephr", o.stepHr);
  o.stepAt = kv.number("stepat", o.stepAt);
  o.validate();
  return o;
}

void SyntheticEcgOptions::validate() const {
  require(hr >= 20 && hr <= 250, "hr", "between 20 and 250 bpm", hr);
  require(hrStd >= 0 && hrStd <= hr / 10, "hrstd", "between 0 and hr/10 bpm", hrStd);
  require(lfhf >= 0 && lfhf <= 100, "lfhf", "between 0 and 100", lfhf);
  require(rate >= 50 && rate <= 20000, "rate", "between 50 and 20000 Hz", rate);
  require(duration > 0 && duration <= 3600, "duration", "above 0 and at most 3600 s", duration);
  require(duration * rate >= 1, "duration", "at least one sample long", duration);
  require(duration * rate <= kMaxSamples, "duration",
          "at most " + number(kMaxSamples / rate) + " s at this rate", duration);
  require(noise >= 0 && noise <= 10, "noise", "between 0 and 10 mV", noise);
  require(wander >= 0 && wander <= 10, "wander", "between 0 and 10 mV", wander);
  require(pvc >= 0 && pvc <= 0.5, "pvc", "between 0 and 0.5", pvc);
  require(amplitude > 0 && amplitude <= 10, "amplitude", "above 0 and at most 10 mV", amplitude);
  require(stepHr == 0 || (stepHr >= 20 && stepHr <= 250), "stephr", "0 or between 20 and 250 bpm",
          stepHr);
  require(stepAt >= 0 && stepAt <= duration, "stepat", "between 0 and the duration", stepAt);
}

std::string SyntheticEcgOptions::toSource() const {
  return "synthetic:hr=" + number(hr) + ",hrstd=" + number(hrStd) + ",lfhf=" + number(lfhf) +
         ",rate=" + number(rate) + ",duration=" + number(duration) + ",noise=" + number(noise) +
         ",wander=" + number(wander) + ",pvc=" + number(pvc) + ",amplitude=" + number(amplitude) +
         ",seed=" + std::to_string(seed) + (af ? ",af=1" : "") +
         (stepHr > 0 ? ",stephr=" + number(stepHr) + ",stepat=" + number(stepAt) : "");
}

SyntheticEcg::SyntheticEcg(const SyntheticEcgOptions& options) : options_(options) {
  options_.validate();
}

EcgSignal SyntheticEcg::generate() const {
  const SyntheticEcgOptions& o = options_;
  const double rrMean = 60.0 / o.hr;
  // z relaxes with a 1 s time constant: 6 s (and two beats) before t = 0 let it settle; the
  // last beat before 0 calibrates the amplitude.
  const auto warmup = static_cast<std::size_t>(std::ceil(std::max(6.0, 2 * rrMean) * o.rate));
  const auto samples = static_cast<std::size_t>(std::llround(o.duration * o.rate));
  const double tStart = -static_cast<double>(warmup) / o.rate;
  const int substeps = static_cast<int>(std::ceil(kMinInternalRateHz / o.rate));

  Random random(o.seed);
  const Tachogram tachogram(o, o.duration - tStart + 2 * rrMean, random);
  const BeatSchedule schedule(tStart + rrMean / 2, o.duration + 2 * rrMean, tachogram, o.pvc, o.af,
                              random);
  const Model model(schedule, o.hr, o.af);
  const Trajectory trajectory = integrate(model, tStart, o.rate, substeps, warmup + samples);

  const RPeaks peaks = findRPeaks(trajectory, schedule, model, o.rate, rrMean, warmup);

  // z is linear in z0 = A sin(2 pi f t): its share is A sin(2 pi f t - phi) / sqrt(1 + w^2),
  // phi = atan(w), w = 2 pi f (the model's first-order relaxation), added here in mV so that
  // the baseline sways by +-wander.
  const double w = kTwoPi * kRsaHz;
  const double scale = o.amplitude / peaks.calibration;
  EcgSignal signal;
  signal.sampleRateHz = o.rate;
  signal.source = o.toSource();
  signal.rPeakTimesS = peaks.timesS;
  signal.rPeakIsPvc = peaks.pvc;
  signal.millivolts.resize(samples);
  for (std::size_t n = 0; n < samples; ++n) {
    const double t = n / o.rate;
    signal.millivolts[n] = scale * trajectory.z[warmup + n] +
                           o.wander * std::sin(w * t - std::atan(w)) + o.noise * random.normal();
  }
  return signal;
}

}  // namespace cardio
