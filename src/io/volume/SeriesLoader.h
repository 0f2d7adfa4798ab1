#pragma once
// Turns a command-line INPUT into a 4D series: `phantom:[key=value,...]`, a 4D folder (one
// volume per phase + manifest.json), a single 4D NRRD/NIfTI, one 3D volume (a series of
// one phase), or DICOM: a folder without manifest.json, or a file without a volume extension
// (DicomSeriesReader). Errors name the file and what is wrong (std::invalid_argument /
// runtime_error).
// NaN/Inf voxels of a file follow `nan` (io/volume/NanPolicy.h, the commands' `--nan`).
#include <string>
#include <vector>

#include "core/PhaseSeries.h"
#include "io/volume/NanPolicy.h"

namespace cardio {

PhaseSeries loadSeries(const std::string& input, NanPolicy nan = NanPolicy::Replace);
// True for what loadSeries reads as DICOM.
bool isDicomInput(const std::string& path);

// Writes `series` to `path`: one .nrrd/.nii/.nii.gz file (.mha/.mhd for a single phase), or
// else a folder of `phaseFormat` files ("mha", "mhd", "nrrd", "nii", "nii.gz") plus
// manifest.json. Returns the paths written.
std::vector<std::string> saveSeries(const PhaseSeries& series, const std::string& path,
                                    const std::string& phaseFormat = "mha");

}  // namespace cardio
