#pragma once
// A grey-scale window over HU: `window` wide, centred on `level` (soft tissue 400/40, lung
// 1500/-600, ...). The preset file format (data/presets/window-level/*.json):
// {"description": "...", "window": 400, "level": 40}.
#include <string>

namespace cardio {

struct WindowLevel {
  double window = 400;
  double level = 40;
  std::string description;

  // Throws std::invalid_argument saying what is wrong (the caller names the file).
  static WindowLevel fromJson(const std::string& text);
  std::string toJson() const;
  double lowerHu() const { return level - window / 2; }
  double upperHu() const { return level + window / 2; }
};

}  // namespace cardio
