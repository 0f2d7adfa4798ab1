#pragma once
// Turns a command-line INPUT into a 4D series: `phantom:[key=value,...]`, a 4D folder (one
// volume per phase + manifest.json), a single 4D NRRD/NIfTI, or one 3D volume (a series of
// one phase). Errors name the file and what is wrong (std::invalid_argument / runtime_error).
#include <string>

#include "core/PhaseSeries.h"

namespace cardio {

PhaseSeries loadSeries(const std::string& input);

}  // namespace cardio
