#pragma once
// MetaImage (.mha, or .mhd + .raw): one 3D volume. VTK 9.1's reader ignores TransformMatrix and
// accepts short files (MetaIO only prints "data not read completely"), so the header is parsed
// and checked here and VTK reads the voxels (which also covers zlib-compressed data). Errors
// are std::invalid_argument naming the file. VolumeFile dispatches here by extension.
#include <string>

#include "core/Volume.h"
#include "io/volume/NanPolicy.h"

namespace cardio {

class MetaImageFile {
 public:
  static Volume read(const std::string& path, NanPolicy nan = NanPolicy::Replace);
  // int16 voxels and geometry bit-exact; `detached` puts the voxels in a .raw file beside the
  // header (.mhd), else after it (.mha).
  static void write(const Volume& volume, const std::string& path, bool detached);
};

}  // namespace cardio
