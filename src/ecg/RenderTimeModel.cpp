#include "ecg/RenderTimeModel.h"

#include <stdexcept>

namespace cardio {

RenderTimeModel::RenderTimeModel(double perRayS, double perStepS, double noise, std::uint64_t seed)
    : perRayS_(perRayS), perStepS_(perStepS), noise_(noise), engine_(seed) {
  if (!(perRayS >= 0) || !(perStepS >= 0) || perRayS + perStepS <= 0)
    throw std::invalid_argument("render time model: costs must be non-negative, not both 0");
  if (!(noise >= 0 && noise < 0.5))
    throw std::invalid_argument("render time model: noise must be in [0, 0.5)");
}

double RenderTimeModel::expectedS(double step, double resolution) const {
  return (perRayS_ + perStepS_ / step) * resolution * resolution;
}

double RenderTimeModel::drawS(double step, double resolution) {
  // The 53 high bits: the same sequence on every platform (std distributions are not).
  const double u = (engine_() >> 11) * 0x1.0p-53;
  return expectedS(step, resolution) * (1 + noise_ * (2 * u - 1));
}

}  // namespace cardio
