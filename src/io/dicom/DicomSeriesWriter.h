#pragma once
// Writes a 4D series as classic CT Image Storage files, one slice per file (vtkDICOMWriter with
// a vtkDICOMCTGenerator), so that scanners' importers and ours group it back into phases: one
// study and frame of reference, one series per phase or one in all, each slice's phase in the
// tags DicomExportOptions selects, R-R interval and heart rate in NominalInterval and HeartRate,
// the direction matrix in ImageOrientationPatient (LPS, oblique kept).
#include <string>
#include <vector>

#include "core/PhaseSeries.h"
#include "io/dicom/DicomExportOptions.h"

namespace cardio {

class DicomSeriesWriter {
 public:
  explicit DicomSeriesWriter(DicomExportOptions options) : options_(options) {}
  // Creates `folder` if needed; returns the files written. Throws std::invalid_argument naming
  // the folder or file when the series cannot be stored (HU out of the pixel range, no write).
  std::vector<std::string> write(const PhaseSeries& series, const std::string& folder) const;

 private:
  DicomExportOptions options_;
};

}  // namespace cardio
