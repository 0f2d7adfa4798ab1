#include "io/volume/SeriesLoader.h"

#include <filesystem>
#include <stdexcept>

#include "core/phantom/HeartPhantom.h"
#include "io/dicom/DicomSeriesReader.h"
#include "io/volume/SeriesFile.h"
#include "io/volume/VolumeFile.h"

namespace cardio {

PhaseSeries loadSeries(const std::string& input, NanPolicy nan) {
  const std::string phantom = "phantom:";
  if (input.rfind(phantom, 0) == 0)
    return HeartPhantom(PhantomOptions::parse(input.substr(phantom.size()))).generate();
  if (input.empty()) throw std::invalid_argument("empty INPUT (a file, a folder or phantom:)");
  if (!std::filesystem::exists(input))
    throw std::invalid_argument(input + ": no such file or folder");
  if (isDicomInput(input)) {
    try {
      return DicomSeriesReader::read(input).series;
    } catch (const DicomNoImageError& e) {
      if (!std::filesystem::is_directory(input)) throw;
      throw std::invalid_argument(std::string(e.what()) + "; nor is it a 4D folder: no " +
                                  SeriesFile::kManifestName +
                                  " (one volume file per phase and a "
                                  "manifest listing them)");
    }
  }
  return SeriesFile::read(input, nan);
}

bool isDicomInput(const std::string& path) {
  namespace fs = std::filesystem;
  if (fs::is_directory(path)) return !fs::exists(fs::path(path) / SeriesFile::kManifestName);
  return fs::is_regular_file(path) && !VolumeFile::hasVolumeExtension(path);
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
