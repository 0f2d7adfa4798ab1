#pragma once
// Temporal interpolation on the CPU: what HWRC's TWO_PHASES shader samples, hu = mix(hu_k,
// hu_k+1, w) (sampling.glsl), applied to whole volumes, so the GPU blend can be checked against it
// and the blend's error against the true motion measured (the phantom at the in-between time).
#include "core/Volume.h"

namespace cardio {

// Voxel-wise (1 - w) a + w b rounded to int16, in a's geometry. Throws std::invalid_argument
// when the dimensions differ or w is outside [0, 1].
Volume temporalBlend(const Volume& a, const Volume& b, double w);

// Root mean square HU difference over all voxels. Throws std::invalid_argument when the
// dimensions differ.
double huRmse(const Volume& a, const Volume& b);

}  // namespace cardio
