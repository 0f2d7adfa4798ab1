#pragma once
// Voxel bytes on disk, as MetaImage, NRRD and NIfTI store them: checks that a file exists and
// holds the bytes its header describes (VTK's readers accept short files without a word), and
// writing a text header followed by raw int16 voxels. Errors are std::invalid_argument naming
// the file.
#include <cstdint>
#include <string>
#include <vector>

#include "core/Volume.h"

namespace cardio {

class RawFile {
 public:
  static void requireFile(const std::string& path);
  static std::uint64_t size(const std::string& path);
  // `layout` (e.g. "7x5x4 MET_SHORT") tells the reader what the `needed` bytes are.
  static void requireBytes(const std::string& path, std::uint64_t available, std::uint64_t needed,
                           const std::string& layout);
  // The data file a header at `headerPath` names, relative to the header's folder unless
  // absolute; throws (naming the header) when it is missing.
  static std::string dataFile(const std::string& headerPath, const std::string& name);

  // `header`, then each volume's voxels in native byte order; `volumes` may be empty.
  static void write(const std::string& path, const std::string& header,
                    const std::vector<const Volume*>& volumes);
};

}  // namespace cardio
