#pragma once
// `--nan replace|refuse`, taken by every command that loads an INPUT (info, render, view,
// bench): what happens to NaN and ±Inf voxels of a floating-point file (io/NanPolicy.h).
#include "ArgParser.h"
#include "io/NanPolicy.h"

namespace cardio {

// Replace unless `--nan` says otherwise; throws UsageError for a value other than the two.
NanPolicy nanOption(const ArgParser& args);

}  // namespace cardio
