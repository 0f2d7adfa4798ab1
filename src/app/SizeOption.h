#pragma once
// The --size WxH option of view and gate.
#include <string>

namespace cardio {

struct Size {
  int width, height;
};

// Throws UsageError unless `text` is WxH with both between 16 and 8192.
Size parseSize(const std::string& text);

}  // namespace cardio
