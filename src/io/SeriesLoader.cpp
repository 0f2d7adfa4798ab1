#include "io/SeriesLoader.h"

#include <filesystem>
#include <stdexcept>

#include "core/HeartPhantom.h"
#include "io/SeriesFile.h"
#include "io/VolumeFile.h"

namespace cardio {

PhaseSeries loadSeries(const std::string& input, NanPolicy nan) {
  const std::string phantom = "phantom:";
  if (input.rfind(phantom, 0) == 0)
    return HeartPhantom(PhantomOptions::parse(input.substr(phantom.size()))).generate();
  if (input.empty()) throw std::invalid_argument("empty INPUT (a file, a folder or phantom:)");
  if (!std::filesystem::exists(input))
    throw std::invalid_argument(input + ": no such file or folder");
  return SeriesFile::read(input, nan);
}

std::vector<std::string> saveSeries(const PhaseSeries& series, const std::string& path,
                                    const std::string& phaseFormat) {
  if (VolumeFile::hasVolumeExtension(path)) {
    SeriesFile::writeFile(series, path);
    return {path};
  }
  return SeriesFile::writeFolder(series, path, VolumeFile::parseFormat(phaseFormat));
}

}  // namespace cardio
