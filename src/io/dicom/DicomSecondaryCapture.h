#pragma once
// A rendered image (screenshot, cine frame) as a DICOM Secondary Capture (vtkDICOMWriter with
// vtkDICOMSCGenerator, 8-bit RGB), filed in the source study: its patient and study identifiers
// come from the study's own files, so a PACS shows the capture beside the CT it was made from.
#include <string>

#include "core/raycast/RgbaImage.h"
#include "io/dicom/DicomSlice.h"

namespace cardio {

class DicomSecondaryCapture {
 public:
  // The study the capture belongs to: the first image DicomFolderScan finds under `dicomPath`.
  // Throws std::invalid_argument when there is none.
  static DicomSlice studyOf(const std::string& dicomPath);
  // Writes `image` (rows top-down in the file; RgbaImage's row 0 is the bottom) to `path`.
  // `study` may be default-constructed: a new study is made up. Throws std::invalid_argument
  // naming the file when it cannot be written.
  static void write(const RgbaImage& image, const std::string& path, const DicomSlice& study,
                    const std::string& description);
};

}  // namespace cardio
