#pragma once
// `bench --suite multires` (bench/MultiresBenchmark.h): options, the table or JSON lines.
#include "ArgParser.h"

namespace cardio {

int runMultiresBench(const ArgParser& args, bool json);

}  // namespace cardio
