#pragma once
// A stored voxel type: the VTK type it reads as and its width, from each format's own name for
// it. Types that are not one CT value per voxel (vectors, RGB, complex) or that VTK cannot hand
// over losslessly (64-bit integers) are refused, saying which.
#include <cstddef>
#include <string>

namespace cardio {

struct VoxelType {
  int vtkType;
  std::size_t bytes;

  // MetaImage ElementType, e.g. "MET_SHORT".
  static VoxelType metaImage(const std::string& name, const std::string& path);
  // NRRD type, e.g. "short", "int16", "signed short int" (case-insensitive).
  static VoxelType nrrd(const std::string& name, const std::string& path);
  // NIfTI-1 datatype code, e.g. 4 (DT_SIGNED_SHORT).
  static VoxelType nifti(int code, const std::string& path);

  static bool littleEndianHost();

 private:
  static VoxelType of(int vtkType);
};

}  // namespace cardio
