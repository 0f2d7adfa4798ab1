#include "io/export/MovieExport.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace cardio {

int MoviePlan::frameCount() const {
  return std::max(1, static_cast<int>(std::lround(cycles * rrSeconds * fps)));
}

void MoviePlan::validate() const {
  if (!(cycles > 0 && cycles <= 1000))
    throw std::invalid_argument("movie: cycles must be in (0, 1000]");
  if (!(rrSeconds >= 0.2 && rrSeconds <= 3.0))
    throw std::invalid_argument("movie: R-R interval must be 0.2 to 3 s (20 to 300 bpm)");
  if (!(fps > 0 && fps <= 240)) throw std::invalid_argument("movie: fps must be in (0, 240]");
  if (!std::isfinite(orbitDegrees)) throw std::invalid_argument("movie: orbit is not a number");
}

MovieExport::MovieExport(const MoviePlan& plan, std::unique_ptr<FrameSink> sink)
    : plan_(plan), sink_(std::move(sink)), frames_(plan.frameCount()) {
  plan_.validate();
  if (!sink_) throw std::invalid_argument("movie: no output");
}

double MovieExport::cardiacTime(int frame) const {
  const double beats = frame / plan_.fps / plan_.rrSeconds;
  return beats - std::floor(beats);
}

double MovieExport::azimuth(int frame) const { return plan_.orbitDegrees * frame / frames_; }

void MovieExport::addFrame(const RgbaImage& frame) {
  if (done()) throw std::logic_error("movie " + sink_->path() + ": export already over");
  sink_->addFrame(frame);
  if (++added_ == frames_) {
    sink_->finish();
    finished_ = true;
  }
}

void MovieExport::cancel() {
  if (finished_ || cancelled_) return;
  sink_->abandon();
  cancelled_ = true;
}

}  // namespace cardio
