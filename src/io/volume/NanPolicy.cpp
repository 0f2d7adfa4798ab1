#include "io/volume/NanPolicy.h"

#include <stdexcept>

namespace cardio {

NanPolicy parseNanPolicy(const std::string& text) {
  if (text == "replace") return NanPolicy::Replace;
  if (text == "refuse") return NanPolicy::Refuse;
  throw std::invalid_argument("--nan expects replace or refuse, got '" + text + "'");
}

}  // namespace cardio
