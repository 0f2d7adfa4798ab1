#include "SizeOption.h"

#include <sstream>

#include "ArgParser.h"

namespace cardio {

Size parseSize(const std::string& text, int minSide, int maxSide) {
  std::istringstream in(text);
  Size s{0, 0};
  char x = 0;
  std::string rest;
  if (!(in >> s.width >> x >> s.height) || x != 'x' || (in >> rest) || s.width < minSide ||
      s.height < minSide || s.width > maxSide || s.height > maxSide)
    throw UsageError("option --size expects WxH between " + std::to_string(minSide) + " and " +
                     std::to_string(maxSide) + ", got '" + text + "'");
  return s;
}

}  // namespace cardio
