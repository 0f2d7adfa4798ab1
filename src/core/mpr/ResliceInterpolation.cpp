#include "core/mpr/ResliceInterpolation.h"

#include <stdexcept>

namespace cardio {

ResliceInterpolation parseResliceInterpolation(const std::string& text) {
  if (text == "nearest") return ResliceInterpolation::Nearest;
  if (text == "linear") return ResliceInterpolation::Linear;
  throw std::invalid_argument("unknown interpolation '" + text + "' (known: nearest, linear)");
}

std::string resliceInterpolationName(ResliceInterpolation interpolation) {
  return interpolation == ResliceInterpolation::Nearest ? "nearest" : "linear";
}

}  // namespace cardio
