#include "core/mpr/WindowLevel.h"

#include <cmath>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace cardio {

WindowLevel WindowLevel::fromJson(const std::string& text) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(std::string("not JSON (") + e.what() + ")");
  }
  WindowLevel wl;
  try {
    if (!j.is_object()) throw std::invalid_argument("not a JSON object");
    wl.window = j.at("window").get<double>();
    wl.level = j.at("level").get<double>();
    wl.description = j.value("description", "");
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(std::string("not a window/level preset (") + e.what() + ")");
  }
  if (!(wl.window > 0) || !std::isfinite(wl.window) || !std::isfinite(wl.level))
    throw std::invalid_argument("window must be a positive number of HU and level finite");
  return wl;
}

std::string WindowLevel::toJson() const {
  nlohmann::ordered_json j;
  if (!description.empty()) j["description"] = description;
  j["window"] = window;
  j["level"] = level;
  return j.dump(2) + "\n";
}

}  // namespace cardio
