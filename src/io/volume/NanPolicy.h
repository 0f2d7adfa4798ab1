#pragma once
// What the readers do with NaN and ±Inf voxels of a floating-point file (`--nan`). Resampled
// studies often carry NaN outside the anatomy; a NaN has no HU, so by default such voxels take
// the lowest finite value of their volume (rendered as the darkest, usually air, never as
// tissue) and a warning on stderr says how many were replaced. Refuse keeps the file out.
#include <string>

namespace cardio {

enum class NanPolicy { Replace, Refuse };

// "replace" or "refuse"; throws std::invalid_argument naming the bad value.
NanPolicy parseNanPolicy(const std::string& text);

}  // namespace cardio
