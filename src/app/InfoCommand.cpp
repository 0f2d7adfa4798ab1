// `cardio4d info INPUT [--json]`: geometry, phases and HU range of any INPUT the loader knows.
#include <algorithm>
#include <optional>
#include <iostream>
#include <nlohmann/json.hpp>

#include "ArgParser.h"
#include "Command.h"
#include "DicomCandidateText.h"
#include "NanOption.h"
#include "core/PaddingHu.h"
#include "io/dicom/DicomSeriesReader.h"
#include "io/volume/SeriesLoader.h"

namespace cardio {
namespace {

const char* const kUsage =
    "usage: cardio4d info INPUT [--json] [--nan replace|refuse]\n\n"
    "Prints the dimensions, spacing, origin and direction of INPUT, its phases with their\n"
    "R-R positions, the R-R interval, the HU range per phase and overall (padding voxels,\n"
    "which DICOM's PixelPaddingValue declares, not counted), and its memory size.\n"
    "INPUT is a 4D folder (manifest.json), a .mha/.mhd/.nrrd/.nii/.nii.gz file, a DICOM\n"
    "folder or file (read as `cardio4d import` does; when it holds several candidate studies,\n"
    "they are listed, as \"candidates\" and \"candidate_reason\" in --json), or\n"
    "phantom:[key=value,...].\n"
    "  --json  print one JSON object\n"
    "  --nan   NaN/Inf voxels of a float file: replace (default: the lowest finite value, with\n"
    "          a warning that counts them) or refuse (the file is not loaded)\n";

struct SeriesInfo {
  std::vector<int> phaseMin, phaseMax;
  int min = 0, max = 0;
  std::size_t bytes = 0, padding = 0;
};

// HU range of the voxels that are not padding (kPaddingHu); padding only reads 0 .. 0.
SeriesInfo measure(const PhaseSeries& series) {
  SeriesInfo info;
  int lo = 32767, hi = -32768;
  for (std::size_t k = 0; k < series.size(); ++k) {
    const Volume& v = series.phase(k).volume;
    int phaseLo = 32767, phaseHi = -32768;
    for (const int16_t* p = v.data(); p != v.data() + v.voxelCount(); ++p)
      if (isPadding(*p)) {
        ++info.padding;
      } else {
        phaseLo = std::min<int>(phaseLo, *p);
        phaseHi = std::max<int>(phaseHi, *p);
      }
    lo = std::min(lo, phaseLo);
    hi = std::max(hi, phaseHi);
    info.phaseMin.push_back(phaseLo <= phaseHi ? phaseLo : 0);
    info.phaseMax.push_back(phaseLo <= phaseHi ? phaseHi : 0);
    info.bytes += v.voxelCount() * sizeof(int16_t);
  }
  info.min = lo <= hi ? lo : 0;
  info.max = lo <= hi ? hi : 0;
  return info;
}

// The series, and for DICOM input the import report (its candidate studies).
struct Loaded {
  PhaseSeries series;
  std::optional<DicomImport> dicom;
};

Loaded load(const std::string& input, NanPolicy nan) {
  if (isDicomInput(input)) try {
      DicomImport r = DicomSeriesReader::read(input);
      PhaseSeries series = std::move(r.series);
      return {std::move(series), std::move(r)};
    } catch (const DicomNoImageError&) {
      // loadSeries says what the folder holds instead.
    }
  return {loadSeries(input, nan), std::nullopt};
}

void printText(const std::string& input, const PhaseSeries& series, const SeriesInfo& info) {
  const VolumeGeometry& g = series.geometry();
  std::cout << input << "\n  dimensions  " << g.dimensions[0] << " x " << g.dimensions[1] << " x "
            << g.dimensions[2] << "\n  spacing     " << g.spacing[0] << " x " << g.spacing[1]
            << " x " << g.spacing[2] << " mm\n  origin      (" << g.origin[0] << ", " << g.origin[1]
            << ", " << g.origin[2] << ") mm\n  direction  ";
  for (int r = 0; r < 3; ++r)
    std::cout << " [" << g.direction[r][0] << " " << g.direction[r][1] << " " << g.direction[r][2]
              << "]";
  std::cout << "\n  phases      " << series.size() << " over R-R " << series.rrIntervalMs()
            << " ms\n";
  for (std::size_t k = 0; k < series.size(); ++k)
    std::cout << "    phase " << k << "  " << series.phase(k).rrPercent << " %  HU "
              << info.phaseMin[k] << " .. " << info.phaseMax[k] << "\n";
  std::cout << "  HU range    " << info.min << " .. " << info.max;
  if (info.padding) std::cout << " (" << info.padding << " padding voxels not counted)";
  std::cout << "\n  memory      " << info.bytes << " bytes (" << info.bytes / (1024.0 * 1024.0)
            << " MiB)\n";
}

void printJson(const std::string& input, const Loaded& loaded, const SeriesInfo& info) {
  const PhaseSeries& series = loaded.series;
  const VolumeGeometry& g = series.geometry();
  std::vector<double> percent;
  for (std::size_t k = 0; k < series.size(); ++k) percent.push_back(series.phase(k).rrPercent);
  nlohmann::json j = {{"input", input},
                      {"dimensions", g.dimensions},
                      {"spacing_mm", g.spacing},
                      {"origin_mm", g.origin},
                      {"direction", g.direction},
                      {"phases", series.size()},
                      {"phase_percent", percent},
                      {"rr_interval_ms", series.rrIntervalMs()},
                      {"hu_min", info.min},
                      {"hu_max", info.max},
                      {"phase_hu_min", info.phaseMin},
                      {"phase_hu_max", info.phaseMax},
                      {"padding_voxels", info.padding},
                      {"bytes", info.bytes}};
  if (loaded.dicom && loaded.dicom->candidates.size() > 1) {
    j["candidates"] = candidatesJson(*loaded.dicom);
    j["candidate_reason"] = loaded.dicom->candidateReason;
  }
  std::cout << j.dump() << "\n";
}

int runInfo(const std::vector<std::string>& argv) {
  const ArgParser args(argv, {"nan"}, {"json"});
  if (args.helpRequested()) {
    std::cout << kUsage;
    return 0;
  }
  if (args.positionals().size() != 1)
    throw UsageError(std::string("expected exactly one INPUT\n") + kUsage);
  const std::string& input = args.positionals().front();
  const Loaded loaded = load(input, nanOption(args));
  const SeriesInfo info = measure(loaded.series);
  if (args.has("json")) {
    printJson(input, loaded, info);
  } else {
    printText(input, loaded.series, info);
    if (loaded.dicom) printCandidates(*loaded.dicom, std::cout);
  }
  return 0;
}

}  // namespace

CARDIO4D_COMMAND("info", "geometry, phases and HU range of an INPUT", runInfo);

}  // namespace cardio
