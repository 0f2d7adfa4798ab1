#pragma once
// The median of timed frames: the middle value of an odd count, the mean of the two middle
// values of an even one (never the slower of two, which would bias every two-frame timing).
#include <vector>

namespace cardio {

// Throws std::invalid_argument for an empty list.
double median(std::vector<double> values);

}  // namespace cardio
