#pragma once
// How a reslice samples the voxels between their centres: nearest voxel or trilinear.
#include <string>

namespace cardio {

enum class ResliceInterpolation { Nearest, Linear };

// "nearest", "linear"; throws std::invalid_argument naming the text otherwise.
ResliceInterpolation parseResliceInterpolation(const std::string& text);
std::string resliceInterpolationName(ResliceInterpolation interpolation);

}  // namespace cardio
