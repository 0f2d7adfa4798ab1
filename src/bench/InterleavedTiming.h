#pragma once
// Side-by-side timing on a shared machine: every run once per round (after a warm-up round), in
// turn, so that a change of load falls on all of them alike; the median ms of each.
#include <functional>
#include <vector>

namespace cardio {

std::vector<double> interleavedMedians(int repeats, const std::vector<std::function<void()>>& runs);

}  // namespace cardio
