#include "core/PhaseSeries.h"

#include <cmath>
#include <stdexcept>

namespace cardio {

PhaseSeries::PhaseSeries(double rrIntervalMs) { setRrIntervalMs(rrIntervalMs); }

void PhaseSeries::setRrIntervalMs(double ms) {
  if (!(ms > 0) || !std::isfinite(ms))
    throw std::invalid_argument("R-R interval must be positive, got " + std::to_string(ms));
  rrIntervalMs_ = ms;
}

void PhaseSeries::add(Volume volume, double rrPercent, const std::string& source) {
  volume.geometry().validate(source);
  if (!(rrPercent >= 0 && rrPercent < 100))
    throw std::invalid_argument(source + ": R-R position " + std::to_string(rrPercent) +
                                " % is outside [0, 100)");
  if (!phases_.empty()) {
    if (!volume.geometry().sameAs(geometry()))
      throw std::invalid_argument(source + ": geometry " + volume.geometry().describe() +
                                  " differs from phase 0 (" + geometry().describe() + ")");
    if (rrPercent <= phases_.back().rrPercent)
      throw std::invalid_argument(source + ": phases must be in increasing R-R order");
  }
  phases_.push_back({std::move(volume), rrPercent});
}

const VolumeGeometry& PhaseSeries::geometry() const {
  if (phases_.empty()) throw std::logic_error("empty phase series has no geometry");
  return phases_.front().volume.geometry();
}

PhaseSeries::Bracket PhaseSeries::bracket(double fraction) const {
  if (phases_.empty()) throw std::logic_error("empty phase series");
  double p = 100.0 * (fraction - std::floor(fraction));
  const std::size_t n = phases_.size();
  for (std::size_t k = 0; k < n; ++k) {
    const double lo = phases_[k].rrPercent;
    const double hi = (k + 1 < n) ? phases_[k + 1].rrPercent : phases_[0].rrPercent + 100.0;
    double q = p < phases_[0].rrPercent ? p + 100.0 : p;
    if (q >= lo && q < hi) return {k, (k + 1) % n, (q - lo) / (hi - lo)};
  }
  return {n - 1, 0, 0.0};
}

}  // namespace cardio
