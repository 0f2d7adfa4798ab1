#pragma once
// The --size WxH option of every command that takes one.
#include <string>

namespace cardio {

struct Size {
  int width, height;
};

// Throws UsageError unless `text` is WxH with both sides between minSide and maxSide.
Size parseSize(const std::string& text, int minSide = 16, int maxSide = 8192);

}  // namespace cardio
