#pragma once
// `--nan replace|refuse`, taken by every command that loads an INPUT (info, render, view,
// bench): what happens to NaN and ±Inf voxels of a floating-point file (io/volume/NanPolicy.h).
#include "ArgParser.h"
#include "io/volume/NanPolicy.h"

namespace cardio {

// Replace unless `--nan` says otherwise; throws UsageError for a value other than the two.
NanPolicy nanOption(const ArgParser& args);

}  // namespace cardio
