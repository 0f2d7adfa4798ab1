#pragma once
// Writes NRRD (teem's "nearly raw raster data"): a short text header, then the raw int16 voxels.
// VTK 9.1 reads NRRD but cannot write it. The header carries "space directions" and "space
// origin" (LPS) so the full geometry round-trips; a 4D file stacks one volume per cardiac phase
// on a fourth "list" axis, with the R-R timing as key/value pairs.
#include <string>
#include <utility>
#include <vector>

#include "core/Volume.h"

namespace cardio {

class NrrdWriter {
 public:
  using KeyValues = std::vector<std::pair<std::string, std::string>>;

  // `volumes` share one geometry (the first's); more than one makes a 4D file. Throws
  // std::invalid_argument naming `path` when it cannot be written.
  static void write(const std::vector<const Volume*>& volumes, const KeyValues& keyValues,
                    const std::string& path);
  static std::string header(const std::vector<const Volume*>& volumes, const KeyValues& keyValues);
};

}  // namespace cardio
