#include "io/volume/VoxelType.h"

#include <vtkAbstractArray.h>
#include <vtkType.h>

#include <cstdint>
#include <map>
#include <stdexcept>

#include "io/volume/HeaderText.h"

namespace cardio {

VoxelType VoxelType::of(int vtkType) {
  return {vtkType, static_cast<std::size_t>(vtkAbstractArray::GetDataTypeSize(vtkType))};
}

VoxelType VoxelType::metaImage(const std::string& name, const std::string& path) {
  static const std::map<std::string, int> types = {
      {"MET_CHAR", VTK_SIGNED_CHAR}, {"MET_UCHAR", VTK_UNSIGNED_CHAR},
      {"MET_SHORT", VTK_SHORT},      {"MET_USHORT", VTK_UNSIGNED_SHORT},
      {"MET_INT", VTK_INT},          {"MET_UINT", VTK_UNSIGNED_INT},
      {"MET_FLOAT", VTK_FLOAT},      {"MET_DOUBLE", VTK_DOUBLE}};
  const auto it = types.find(name);
  if (it != types.end()) return of(it->second);
  std::string why = "not a CT voxel type";
  if (name.find("ARRAY") != std::string::npos) why = "vector voxels, not one scalar per voxel";
  if (name.find("LONG") != std::string::npos) why = "64-bit integers are not supported";
  throw std::invalid_argument(path + ": unsupported ElementType " + name + " (" + why + ")");
}

VoxelType VoxelType::nrrd(const std::string& name, const std::string& path) {
  static const std::map<std::string, int> types = {{"signed char", VTK_SIGNED_CHAR},
                                                   {"int8", VTK_SIGNED_CHAR},
                                                   {"int8_t", VTK_SIGNED_CHAR},
                                                   {"uchar", VTK_UNSIGNED_CHAR},
                                                   {"unsigned char", VTK_UNSIGNED_CHAR},
                                                   {"uint8", VTK_UNSIGNED_CHAR},
                                                   {"uint8_t", VTK_UNSIGNED_CHAR},
                                                   {"short", VTK_SHORT},
                                                   {"short int", VTK_SHORT},
                                                   {"signed short", VTK_SHORT},
                                                   {"signed short int", VTK_SHORT},
                                                   {"int16", VTK_SHORT},
                                                   {"int16_t", VTK_SHORT},
                                                   {"ushort", VTK_UNSIGNED_SHORT},
                                                   {"unsigned short", VTK_UNSIGNED_SHORT},
                                                   {"unsigned short int", VTK_UNSIGNED_SHORT},
                                                   {"uint16", VTK_UNSIGNED_SHORT},
                                                   {"uint16_t", VTK_UNSIGNED_SHORT},
                                                   {"int", VTK_INT},
                                                   {"signed int", VTK_INT},
                                                   {"int32", VTK_INT},
                                                   {"int32_t", VTK_INT},
                                                   {"uint", VTK_UNSIGNED_INT},
                                                   {"unsigned int", VTK_UNSIGNED_INT},
                                                   {"uint32", VTK_UNSIGNED_INT},
                                                   {"uint32_t", VTK_UNSIGNED_INT},
                                                   {"float", VTK_FLOAT},
                                                   {"double", VTK_DOUBLE}};
  const auto it = types.find(HeaderText::lower(name));
  if (it != types.end()) return of(it->second);
  const bool wide = name.find("64") != std::string::npos || name.find("long") != std::string::npos;
  throw std::invalid_argument(path + ": unsupported NRRD type '" + name + "'" +
                              (wide ? " (64-bit integers are not supported)" : ""));
}

VoxelType VoxelType::nifti(int code, const std::string& path) {
  static const std::map<int, int> types = {
      {2, VTK_UNSIGNED_CHAR},    {4, VTK_SHORT},         {8, VTK_INT},
      {16, VTK_FLOAT},           {64, VTK_DOUBLE},       {256, VTK_SIGNED_CHAR},
      {512, VTK_UNSIGNED_SHORT}, {768, VTK_UNSIGNED_INT}};
  const auto it = types.find(code);
  if (it != types.end()) return of(it->second);
  std::string what = "datatype " + std::to_string(code);
  if (code == 32 || code == 1792 || code == 2048) what += " (complex)";
  if (code == 128 || code == 2304) what += " (RGB)";
  if (code == 1024 || code == 1280) what += " (64-bit integer)";
  throw std::invalid_argument(path + ": unsupported NIfTI " + what);
}

bool VoxelType::littleEndianHost() {
  const std::uint16_t probe = 1;
  return *reinterpret_cast<const unsigned char*>(&probe) == 1;
}

}  // namespace cardio
