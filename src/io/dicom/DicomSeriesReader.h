#pragma once
// Opens a scanner's DICOM export as a 4D series: scans the folder (DicomFolderScan), keeps the
// series asked for, finds the candidate studies and takes one (DicomCandidates: stacks of one
// geometry across series, split by series where two would put planes at one position in one
// phase), splits it into phases (DicomPhaseKey), builds each phase's grid (DicomStackGeometry)
// and decodes it to int16 HU (DicomPixelReader). Phases must agree in slice count and geometry;
// a closed loop's 100 % phase repeating 0 % is dropped. Errors are std::invalid_argument naming
// the folder, files and what is wrong.
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/PhaseSeries.h"
#include "io/dicom/DicomFolderScan.h"

namespace cardio {

struct DicomImportOptions {
  // When set: only the planes of these SeriesInstanceUIDs are considered (a UID not found is
  // refused); among them, candidates are found and chosen as without it.
  std::vector<std::string> seriesUids;
  bool resampleGaps = false;  // uneven slice spacing resampled (with a warning), not refused
  bool rectifyTilt = false;   // gantry-tilted stacks rectified (with a warning), not refused
  DicomProgress progress;     // headers, then pixels phase by phase
};

struct DicomPhaseReport {
  double rrPercent = 0.0;
  std::size_t slices = 0;
  std::vector<std::string> seriesUids;
  std::string firstFile;
};

// A candidate study found (DicomCandidates), for the report.
struct DicomCandidateReport {
  std::vector<std::string> seriesUids, seriesDescriptions;  // by SeriesNumber
  std::size_t phases = 0, images = 0;
  std::string key;
  int columns = 0, rows = 0;
};

struct DicomImport {
  PhaseSeries series;
  std::string key;  // the phase key used
  std::string studyUid, frameOfReferenceUid, transferSyntaxUid;
  std::vector<DicomPhaseReport> phases;
  std::vector<std::string> warnings;
  std::size_t files = 0, nonDicomFiles = 0, nonImageDicomFiles = 0, unreadableFiles = 0;
  std::size_t multiFrameDecodes = 0;  // multi-frame files decoded (each once, for all phases)
  std::size_t stacksFound = 0;  // stacks of one geometry (studies, localizers, reconstructions)
  std::vector<DicomCandidateReport> candidates;  // [0] is the one loaded
  std::string candidateReason;                   // why; empty when it was the only one
};

// A folder or file holding no DICOM image at all (message says what it holds instead).
struct DicomNoImageError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

class DicomSeriesReader {
 public:
  static DicomImport read(const std::string& path, const DicomImportOptions& options = {});
};

}  // namespace cardio
