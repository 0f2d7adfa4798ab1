#pragma once
// The transfer-function and window/level presets, read at run time from JSON files:
// <folder>/transfer-functions/<name>.json and <folder>/window-level/<name>.json, the name being
// the file's stem. The standard folders, searched in this order with later ones overriding a
// preset of the same name:
//   1. the data folder's presets/: $CARDIO4D_DATA_DIR when set, else the folder CMake was
//      configured with (-DCARDIO4D_DATA_DIR, default the source tree's data/);
//   2. the user's own: $XDG_CONFIG_HOME/cardio4d/presets (~/.config/cardio4d/presets when
//      XDG_CONFIG_HOME is unset), which need not exist.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "core/raycast/TransferFunction.h"
#include "core/mpr/WindowLevel.h"

namespace cardio {

class PresetLibrary {
 public:
  // Reads every preset in `folders` (a folder that does not exist is skipped). Throws
  // std::invalid_argument naming the file for a malformed one.
  explicit PresetLibrary(const std::vector<std::filesystem::path>& folders);

  // The standard folders, from the environment as it is now. Throws std::invalid_argument when
  // the data folder does not exist (naming it and where it came from).
  static std::vector<std::filesystem::path> standardFolders();
  // Loaded once, on first use, from standardFolders().
  static const PresetLibrary& standard();

  // Throw std::invalid_argument for an unknown name, listing the known ones.
  const TransferFunction& transferFunction(const std::string& name) const;
  const WindowLevel& windowLevel(const std::string& name) const;
  std::vector<std::string> transferFunctionNames() const;  // sorted
  std::vector<std::string> windowLevelNames() const;       // sorted
  // The file a preset was read from ("transfer-functions" or "window-level").
  std::filesystem::path fileOf(const std::string& kind, const std::string& name) const;

 private:
  template <typename Preset>
  struct Entry {
    Preset preset;
    std::filesystem::path file;
  };
  std::map<std::string, Entry<TransferFunction>> transferFunctions_;
  std::map<std::string, Entry<WindowLevel>> windowLevels_;
};

// PresetLibrary::standard().transferFunction(name), the one callers use.
TransferFunction transferFunctionPreset(const std::string& name);
std::vector<std::string> transferFunctionPresetNames();

}  // namespace cardio
