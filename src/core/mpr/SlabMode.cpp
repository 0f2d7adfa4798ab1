#include "core/mpr/SlabMode.h"

#include <stdexcept>

namespace cardio {

SlabMode parseSlabMode(const std::string& text) {
  if (text == "thin") return SlabMode::Thin;
  if (text == "mip") return SlabMode::Mip;
  if (text == "minip") return SlabMode::MinIp;
  if (text == "mean") return SlabMode::Mean;
  throw std::invalid_argument("unknown slab mode '" + text + "' (known: thin, mip, minip, mean)");
}

std::string slabModeName(SlabMode mode) {
  switch (mode) {
    case SlabMode::Mip:
      return "mip";
    case SlabMode::MinIp:
      return "minip";
    case SlabMode::Mean:
      return "mean";
    default:
      return "thin";
  }
}

}  // namespace cardio
