#pragma once
// Finds the DICOM images under a folder (any depth, any file names; vtkDICOMDirectory decides
// what is DICOM) or in one file, and reads every header (vtkDICOMParser, both cores) into one
// DicomSlice per image plane, frames of multi-frame files each with their own per-frame
// functional groups. Files that are not DICOM are counted and ignored.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "io/dicom/DicomSlice.h"

namespace cardio {

struct DicomScan {
  std::vector<DicomSlice> slices;
  std::size_t files = 0;               // regular files looked at
  std::size_t nonDicomFiles = 0;       // not DICOM: ignored
  std::size_t nonImageDicomFiles = 0;  // DICOM without an image (DICOMDIR, reports): ignored
  std::vector<std::string> unreadableFiles;
};

// Called from the calling thread as work completes: a stage ("headers", "pixels"), how much of
// it is done, and its total.
using DicomProgress = std::function<void(const char* stage, std::size_t done, std::size_t total)>;

class DicomFolderScan {
 public:
  // Throws std::invalid_argument naming the file whose header cannot be parsed.
  static DicomScan scan(const std::string& path, const DicomProgress& progress = {});
};

}  // namespace cardio
