#pragma once
// `bench --suite stereo` (bench/StereoBenchmark.h): options, the table or JSON lines.
#include "ArgParser.h"

namespace cardio {

int runStereoBench(const ArgParser& args, bool json);

}  // namespace cardio
