#include "io/PresetLibrary.h"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace cardio {

namespace fs = std::filesystem;

namespace {

std::string readText(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::invalid_argument("preset file " + file.string() + ": cannot be read");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The *.json files of folder/kind, in name order so a listing is stable.
std::vector<fs::path> presetFiles(const fs::path& folder, const char* kind) {
  std::vector<fs::path> files;
  std::error_code ec;
  const fs::path dir = folder / kind;
  if (!fs::is_directory(dir, ec)) return files;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.path().extension() == ".json") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

template <typename Preset, typename Parse>
void readKind(const fs::path& folder, const char* kind, Parse parse,
              std::map<std::string, Preset>& into) {
  for (const auto& file : presetFiles(folder, kind)) {
    try {
      into[file.stem().string()] = {parse(readText(file)), file};
    } catch (const std::invalid_argument& e) {
      const std::string what = e.what();
      if (what.rfind("preset file ", 0) == 0) throw;
      throw std::invalid_argument("preset file " + file.string() + ": " + what);
    }
  }
}

template <typename Map>
std::vector<std::string> namesOf(const Map& map) {
  std::vector<std::string> names;
  for (const auto& [name, entry] : map) names.push_back(name);
  return names;
}

template <typename Map>
const auto& find(const Map& map, const std::string& name, const char* what) {
  const auto it = map.find(name);
  if (it == map.end()) {
    std::string known;
    for (const auto& n : namesOf(map)) known += (known.empty() ? "" : ", ") + n;
    throw std::invalid_argument("unknown " + std::string(what) + " preset '" + name +
                                "' (known: " + known + ")");
  }
  return it->second;
}

fs::path userFolder() {
  if (const char* xdg = std::getenv("XDG_CONFIG_HOME"); xdg && *xdg)
    return fs::path(xdg) / "cardio4d" / "presets";
  if (const char* home = std::getenv("HOME"); home && *home)
    return fs::path(home) / ".config" / "cardio4d" / "presets";
  return {};
}

}  // namespace

PresetLibrary::PresetLibrary(const std::vector<fs::path>& folders) {
  for (const auto& folder : folders) {
    readKind(folder, "transfer-functions", TransferFunction::fromJson, transferFunctions_);
    readKind(folder, "window-level", WindowLevel::fromJson, windowLevels_);
  }
}

std::vector<fs::path> PresetLibrary::standardFolders() {
  const char* env = std::getenv("CARDIO4D_DATA_DIR");
  const bool fromEnv = env && *env;
  const fs::path data = fromEnv ? fs::path(env) : fs::path(CARDIO4D_DATA_DIR);
  std::error_code ec;
  if (!fs::is_directory(data / "presets", ec))
    throw std::invalid_argument(
        "no presets folder in " + data.string() +
        (fromEnv ? " (from the environment variable CARDIO4D_DATA_DIR)"
                 : " (the data folder cardio4d was built with; set CARDIO4D_DATA_DIR to the "
                   "folder holding presets/)"));
  std::vector<fs::path> folders{data / "presets"};
  if (const fs::path user = userFolder(); !user.empty()) folders.push_back(user);
  return folders;
}

const PresetLibrary& PresetLibrary::standard() {
  static const PresetLibrary library(standardFolders());
  return library;
}

const TransferFunction& PresetLibrary::transferFunction(const std::string& name) const {
  return find(transferFunctions_, name, "transfer function").preset;
}

const WindowLevel& PresetLibrary::windowLevel(const std::string& name) const {
  return find(windowLevels_, name, "window/level").preset;
}

std::vector<std::string> PresetLibrary::transferFunctionNames() const {
  return namesOf(transferFunctions_);
}

std::vector<std::string> PresetLibrary::windowLevelNames() const { return namesOf(windowLevels_); }

fs::path PresetLibrary::fileOf(const std::string& kind, const std::string& name) const {
  if (kind == "transfer-functions") return find(transferFunctions_, name, "transfer function").file;
  if (kind == "window-level") return find(windowLevels_, name, "window/level").file;
  throw std::invalid_argument("unknown preset kind '" + kind + "'");
}

TransferFunction transferFunctionPreset(const std::string& name) {
  return PresetLibrary::standard().transferFunction(name);
}

std::vector<std::string> transferFunctionPresetNames() {
  return PresetLibrary::standard().transferFunctionNames();
}

}  // namespace cardio
