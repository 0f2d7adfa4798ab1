#include "SizeOption.h"

#include <sstream>

#include "ArgParser.h"

namespace cardio {

Size parseSize(const std::string& text) {
  std::istringstream in(text);
  Size s{0, 0};
  char x = 0;
  std::string rest;
  if (!(in >> s.width >> x >> s.height) || x != 'x' || (in >> rest) || s.width < 16 ||
      s.height < 16 || s.width > 8192 || s.height > 8192)
    throw UsageError("option --size expects WxH between 16 and 8192, got '" + text + "'");
  return s;
}

}  // namespace cardio
