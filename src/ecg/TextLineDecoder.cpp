#include "ecg/TextLineDecoder.h"

#include <cmath>
#include <cstdlib>

namespace cardio {

void TextLineDecoder::decode(const std::uint8_t* bytes, std::size_t n, std::vector<Item>& out) {
  for (std::size_t i = 0; i < n; ++i) {
    const char c = static_cast<char>(bytes[i]);
    if (c == '\n') {
      finishLine(out);
    } else if (line_.size() < kMaxLine) {
      line_ += c;
    } else {
      overlong_ = true;
      ++badBytes_;
    }
  }
}

void TextLineDecoder::finishLine(std::vector<Item>& out) {
  const auto first = line_.find_first_not_of(" \t\r");
  const auto last = line_.find_last_not_of(" \t\r");
  const std::string text = first == std::string::npos ? "" : line_.substr(first, last - first + 1);
  const std::size_t length = line_.size() + 1;
  const bool overlong = overlong_;
  line_.clear();
  overlong_ = false;
  if (overlong) {
    badBytes_ += length;
    return;
  }
  if (text.empty()) return;
  if (text == "!") {
    out.push_back({true, 0});
    return;
  }
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end == text.c_str() + text.size() && std::abs(v) <= maxAbsValue_) {
    out.push_back({false, v});
  } else {
    badBytes_ += length;
  }
}

void TextLineDecoder::reset() {
  line_.clear();
  overlong_ = false;
}

}  // namespace cardio
