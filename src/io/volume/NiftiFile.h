#pragma once
// NIfTI-1 (.nii, .nii.gz) through VTK: 3D, or 4D with the cardiac phase as the time axis and our
// R-R timing in the 80-character description. VTK hands back the voxels in an order whose
// (I,J,K) is right-handed (reversing the slices when the file's qfac is -1) and a qform/sform
// matrix from VTK data coordinates to RAS. We undo the slice reversal, so a Volume always holds
// the file's voxel order, and convert the matrix to LPS direction and origin. Errors are
// std::invalid_argument naming the file (VTK does not report truncated or corrupt .nii.gz).
// VolumeFile dispatches here by extension.
#include <string>
#include <vector>

#include "io/volume/NanPolicy.h"
#include "io/volume/VolumeStack.h"

namespace cardio {

class NiftiFile {
 public:
  static VolumeStack read(const std::string& path, NanPolicy nan = NanPolicy::Replace);
  // `volumes` (at least one, all of the first's geometry, as VolumeFile::write checks) as int16,
  // geometry to float precision; unequal R-R positions that do not fit the description are
  // refused.
  static void write(const std::vector<const Volume*>& volumes, const CardiacTiming& timing,
                    const std::string& path);
};

}  // namespace cardio
