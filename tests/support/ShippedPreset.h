#pragma once
// A transfer-function preset shipped in data/presets, read as io's PresetLibrary reads it (core
// parses, io finds the file), for the suites that link core alone.
#include <fstream>
#include <sstream>
#include <string>

#include "core/raycast/TransferFunction.h"

namespace cardio {

inline TransferFunction shippedPreset(const std::string& name) {
  std::ifstream in(std::string(CARDIO4D_SOURCE_DIR) + "/data/presets/transfer-functions/" + name +
                   ".json");
  std::ostringstream text;
  text << in.rdbuf();
  return TransferFunction::fromJson(text.str());
}

}  // namespace cardio
