#pragma once
// How the samples of a thick slab along the plane's normal become one pixel: thin (the plane
// itself), maximum (MIP), minimum (MinIP) or mean intensity projection.
#include <string>

namespace cardio {

enum class SlabMode { Thin, Mip, MinIp, Mean };

// "thin", "mip", "minip", "mean"; throws std::invalid_argument naming the text otherwise.
SlabMode parseSlabMode(const std::string& text);
std::string slabModeName(SlabMode mode);

}  // namespace cardio
