#pragma once
// NRRD (teem's "nearly raw raster data", .nrrd): a short text header, then raw or gzip-encoded
// voxels, attached or in a detached data file. 3D, or 4D with the cardiac phase as the fourth
// axis and the R-R timing as key/value pairs. VTK 9.1's reader drops "space directions" and
// takes a 4th axis for components, and VTK cannot write NRRD, so both directions are ours.
// Errors are std::invalid_argument naming the file. VolumeFile dispatches here by extension.
#include <string>
#include <vector>

#include "io/volume/NanPolicy.h"
#include "io/volume/VolumeStack.h"

namespace cardio {

class NrrdFile {
 public:
  static VolumeStack read(const std::string& path, NanPolicy nan = NanPolicy::Replace);
  // `volumes` (at least one, all of the first's geometry, as VolumeFile::write checks) as int16
  // with "space directions" and "space origin" in LPS, so the geometry round-trips bit-exact;
  // more than one makes a 4D file on a "list" axis, `timing` stored with it.
  static void write(const std::vector<const Volume*>& volumes, const CardiacTiming& timing,
                    const std::string& path);
};

}  // namespace cardio
