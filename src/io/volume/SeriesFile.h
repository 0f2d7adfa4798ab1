#pragma once
// A 4D cardiac series on disk, as one of:
//  - a folder with one 3D volume file per phase and manifest.json:
//    {"format":"cardio4d-series","version":1,"rr_interval_ms":833.3,
//     "phases":[{"file":"phase_00.mha","rr_percent":0},...]}
//    and, for a study imported from DICOM, its identifiers (PhaseSeries::dicomUids):
//     "dicom":{"study_uid":"...","series_uids":["..."],"frame_of_reference_uid":"..."}
//  - one 4D NRRD or NIfTI file (4th axis = phase; R-R positions equally spaced unless the file
//    stores them, see VolumeFile);
//  - one 3D file: a series of one phase at 0 %.
// Errors are std::invalid_argument naming the file (the manifest, or the phase file) and what is
// wrong: no manifest, not JSON, a listed file missing, R-R positions not increasing, phases of
// different geometry, and every volume-file problem VolumeFile reports.
#include <string>
#include <vector>

#include "core/PhaseSeries.h"
#include "io/volume/VolumeFile.h"

namespace cardio {

class SeriesFile {
 public:
  static constexpr const char* kManifestName = "manifest.json";

  // A folder (with manifest.json) or a volume file.
  // NaN/Inf voxels follow `nan` (io/volume/NanPolicy.h).
  static PhaseSeries read(const std::string& path, NanPolicy nan = NanPolicy::Replace);
  static PhaseSeries readFolder(const std::string& folder, NanPolicy nan = NanPolicy::Replace);
  static PhaseSeries readFile(const std::string& path, NanPolicy nan = NanPolicy::Replace);

  // Creates `folder` if needed; writes phase_00.<ext> ... and manifest.json. Returns the paths
  // written, manifest last.
  static std::vector<std::string> writeFolder(const PhaseSeries& series, const std::string& folder,
                                              VolumeFormat phaseFormat = VolumeFormat::MetaImage);
  // One 4D .nrrd/.nii/.nii.gz file (or any format for a single phase).
  static void writeFile(const PhaseSeries& series, const std::string& path);
};

}  // namespace cardio
