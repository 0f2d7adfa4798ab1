#include "core/TemporalBlend.h"

#include <cmath>
#include <stdexcept>

namespace cardio {

namespace {
void requireSameDimensions(const Volume& a, const Volume& b, const char* what) {
  if (a.dimensions() != b.dimensions())
    throw std::invalid_argument(std::string(what) + ": the volumes' dimensions differ");
}
}  // namespace

Volume temporalBlend(const Volume& a, const Volume& b, double w) {
  requireSameDimensions(a, b, "temporal blend");
  if (!(w >= 0.0 && w <= 1.0))
    throw std::invalid_argument("temporal blend: weight " + std::to_string(w) +
                                " is outside [0, 1]");
  Volume out(a.geometry());
  for (std::size_t i = 0; i < a.voxelCount(); ++i)
    out.data()[i] = static_cast<int16_t>(std::lround((1.0 - w) * a.data()[i] + w * b.data()[i]));
  return out;
}

double huRmse(const Volume& a, const Volume& b) {
  requireSameDimensions(a, b, "HU RMSE");
  double sum = 0;
  for (std::size_t i = 0; i < a.voxelCount(); ++i) {
    const double d = double(a.data()[i]) - b.data()[i];
    sum += d * d;
  }
  return a.voxelCount() ? std::sqrt(sum / a.voxelCount()) : 0.0;
}

}  // namespace cardio
