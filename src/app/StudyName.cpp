#include "StudyName.h"

#include <filesystem>

namespace cardio {

std::string studyName(const std::string& input) {
  if (input.rfind("phantom:", 0) == 0) return input;
  return std::filesystem::absolute(input).lexically_normal().string();
}

}  // namespace cardio
