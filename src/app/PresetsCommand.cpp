// `cardio4d presets [--json]`: the transfer-function and window/level presets the program has
// loaded, each with the file it came from (io/PresetLibrary: data/presets, then the user's
// $XDG_CONFIG_HOME/cardio4d/presets).
#include <cstdio>
#include <iostream>

#include <nlohmann/json.hpp>

#include "ArgParser.h"
#include "Command.h"
#include "io/PresetLibrary.h"

namespace cardio {
namespace {

const char* const kUsage =
    "usage: cardio4d presets [--json]\n\n"
    "Lists the transfer-function presets (render --tf NAME, the viewer's menu) and the\n"
    "window/level presets, with the file each was read from. They are JSON files in\n"
    "$CARDIO4D_DATA_DIR/presets (default: the data/ folder cardio4d was built with), then in\n"
    "$XDG_CONFIG_HOME/cardio4d/presets (~/.config/cardio4d/presets), where a file of the same\n"
    "name overrides a shipped one. A malformed file is refused with its name.\n"
    "  --json  print one JSON object\n";

int runPresets(const std::vector<std::string>& argv) {
  const ArgParser args(argv, {}, {"json"});
  if (args.helpRequested()) {
    std::cout << kUsage;
    return 0;
  }
  const PresetLibrary& library = PresetLibrary::standard();
  nlohmann::ordered_json j;
  j["folders"] = nlohmann::json::array();
  for (const auto& folder : PresetLibrary::standardFolders())
    j["folders"].push_back(folder.string());
  for (const auto& name : library.transferFunctionNames())
    j["transfer_functions"][name] = library.fileOf("transfer-functions", name).string();
  for (const auto& name : library.windowLevelNames()) {
    const WindowLevel& wl = library.windowLevel(name);
    j["window_level"][name] = {{"window", wl.window},
                               {"level", wl.level},
                               {"file", library.fileOf("window-level", name).string()}};
  }
  if (args.has("json")) {
    std::cout << j.dump() << "\n";
    return 0;
  }
  std::printf("transfer functions:\n");
  for (const auto& [name, file] : j["transfer_functions"].items())
    std::printf("  %-14s %s\n", name.c_str(), file.get<std::string>().c_str());
  std::printf("window/level (W/L, HU):\n");
  for (const auto& [name, wl] : j["window_level"].items())
    std::printf("  %-14s %6.0f / %-6.0f %s\n", name.c_str(), wl["window"].get<double>(),
                wl["level"].get<double>(), wl["file"].get<std::string>().c_str());
  return 0;
}

}  // namespace

CARDIO4D_COMMAND("presets", "the transfer-function and window/level presets and their files",
                 runPresets);

}  // namespace cardio
