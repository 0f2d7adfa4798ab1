#include "core/raycast/RenderScaleControl.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace cardio {

namespace {

void requireTime(double s, const char* what) {
  if (!std::isfinite(s) || s < 0)
    throw std::invalid_argument(std::string("RenderScaleControl: ") + what +
                                " must be a finite time >= 0, got " + std::to_string(s));
}

}  // namespace

RenderScaleControl::RenderScaleControl(double minimum) : minimum_(minimum) {
  if (!(minimum > 0 && minimum <= 1))
    throw std::invalid_argument("RenderScaleControl: the minimum scale must be in (0, 1], got " +
                                std::to_string(minimum));
}

double RenderScaleControl::update(double renderS, double otherS, double budgetS) {
  requireTime(renderS, "the 3D render time");
  requireTime(otherS, "the rest of the frame");
  if (!std::isfinite(budgetS) || budgetS <= 0)
    throw std::invalid_argument("RenderScaleControl: the budget must be a positive time, got " +
                                std::to_string(budgetS));
  // t3d = c s^2: this frame's estimate of c, averaged with the last (one frame's noise halved).
  const double measured = renderS / (scale_ * scale_);
  fullS_ = fullS_ > 0 ? 0.5 * (fullS_ + measured) : measured;
  const double left = budgetS - otherS;
  const double wanted =
      left <= 0 || fullS_ <= 0 ? (left <= 0 ? minimum_ : 1.0) : std::sqrt(left / fullS_);
  const double next = std::clamp(wanted, minimum_, 1.0);
  const bool bound = next == minimum_ || next == 1.0;
  if (bound || std::abs(next - scale_) > kDeadBand * scale_) scale_ = next;
  return scale_;
}

}  // namespace cardio
