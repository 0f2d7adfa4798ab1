#pragma once
// `bench --suite mpr` (bench/MprBenchmark.h): options, the table or JSON lines, the ratios.
#include "ArgParser.h"

namespace cardio {

int runMprBench(const ArgParser& args, bool json);

}  // namespace cardio
