#include "core/TextFormat.h"

#include <cstdio>

namespace cardio {

std::string formatNumbers(const char* pattern, double a, double b, double c) {
  char text[160];
  std::snprintf(text, sizeof text, pattern, a, b, c);
  return text;
}

}  // namespace cardio
