#pragma once
// printf-style text of up to three numbers (labels of measurements, report cells).
#include <string>

namespace cardio {

std::string formatNumbers(const char* pattern, double a, double b = 0, double c = 0);

}  // namespace cardio
