#pragma once
// Runs task(0 .. count - 1) on every core with std::thread; tasks are handed out one at a time,
// and each must write only its own part of the output, so results do not depend on scheduling.
#include <functional>

namespace cardio {

void parallelFor(long count, const std::function<void(long)>& task);

}  // namespace cardio
