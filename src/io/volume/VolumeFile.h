#pragma once
// CT volumes in the research formats: MetaImage (.mha, .mhd + .raw), NRRD
// (.nrrd) and NIfTI-1
// (.nii, .nii.gz), 3D or 4D (NRRD and NIfTI: the fourth axis is the cardiac
// phase). Geometry is LPS as in VolumeGeometry; NIfTI's RAS is converted both
// ways. This facade picks the format by extension and hands over to
// MetaImageFile, NrrdFile or NiftiFile, with every problem reported as
// std::invalid_argument naming the file: missing, truncated (checked against
// the file size, since VTK's readers do not report it), impossible dimensions,
// unsupported voxel type. NaN/Inf voxels follow `nan` (io/volume/NanPolicy.h):
// replaced by the lowest finite value with a warning, or refused naming the
// voxel. docs/ORIENTATION.md says how each format's axes map to LPS.
#include <string>
#include <vector>

#include "core/Volume.h"
#include "io/volume/NanPolicy.h"
#include "io/volume/VolumeStack.h"

namespace cardio {

enum class VolumeFormat { MetaImage, MetaImageDetached, Nrrd, Nifti, NiftiGz };

class VolumeFile {
 public:
  // Throws std::invalid_argument naming `path` when its extension is none of
  // the formats.
  static VolumeFormat formatOf(const std::string& path);
  static bool hasVolumeExtension(const std::string& path);
  // "mha", "mhd", "nrrd", "nii", "nii.gz"; parseFormat is the inverse and
  // throws for others.
  static std::string extension(VolumeFormat format);
  static VolumeFormat parseFormat(const std::string& extension);
  static bool holdsSeries(VolumeFormat format) {
    return format != VolumeFormat::MetaImage && format != VolumeFormat::MetaImageDetached;
  }

  static VolumeStack read(const std::string& path, NanPolicy nan = NanPolicy::Replace);
  // Exactly one 3D volume: a 4D file is refused.
  static Volume readVolume(const std::string& path, NanPolicy nan = NanPolicy::Replace);

  // int16 voxels bit-exact, geometry exact (NIfTI: to float precision). More
  // than one volume makes a 4D file (NRRD, NIfTI only); `timing` is stored
  // where the format can hold it (NIfTI keeps unequal R-R positions in its
  // 80-character description, else refuses them).
  static void write(const std::vector<const Volume*>& volumes, const CardiacTiming& timing,
                    const std::string& path);
  static void write(const Volume& volume, const std::string& path);
};

}  // namespace cardio
