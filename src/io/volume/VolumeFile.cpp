#include "io/volume/VolumeFile.h"

#include <stdexcept>

#include "io/volume/HeaderText.h"
#include "io/volume/MetaImageFile.h"
#include "io/volume/NiftiFile.h"
#include "io/volume/NrrdFile.h"
#include "io/volume/RawFile.h"

namespace cardio {

namespace {

// Throws unless `volumes` can go into one file of `format` as they are.
void checkWritable(const std::vector<const Volume*>& volumes, const CardiacTiming& timing,
                   VolumeFormat format, const std::string& path) {
  if (volumes.empty()) throw std::invalid_argument(path + ": no volume to write");
  for (std::size_t k = 1; k < volumes.size(); ++k)
    if (!volumes[k]->geometry().sameAs(volumes.front()->geometry()))
      throw std::invalid_argument(path + ": phase " + std::to_string(k) +
                                  " has another geometry than phase 0");
  if (!timing.rrPercent.empty() && timing.rrPercent.size() != volumes.size())
    throw std::invalid_argument(path + ": " + std::to_string(timing.rrPercent.size()) +
                                " R-R positions for " + std::to_string(volumes.size()) +
                                " volumes");
  if (volumes.size() > 1 && !VolumeFile::holdsSeries(format))
    throw std::invalid_argument(path + ": a MetaImage holds one 3D volume; write " +
                                std::to_string(volumes.size()) +
                                " phases as a folder or a .nrrd / .nii file");
}

}  // namespace

VolumeFormat VolumeFile::formatOf(const std::string& path) {
  const std::string p = HeaderText::lower(path);
  if (HeaderText::endsWith(p, ".mha")) return VolumeFormat::MetaImage;
  if (HeaderText::endsWith(p, ".mhd")) return VolumeFormat::MetaImageDetached;
  if (HeaderText::endsWith(p, ".nrrd")) return VolumeFormat::Nrrd;
  if (HeaderText::endsWith(p, ".nii")) return VolumeFormat::Nifti;
  if (HeaderText::endsWith(p, ".nii.gz")) return VolumeFormat::NiftiGz;
  throw std::invalid_argument(
      path + ": unknown volume format (expected .mha, .mhd, .nrrd, .nii, .nii.gz)");
}

bool VolumeFile::hasVolumeExtension(const std::string& path) {
  try {
    formatOf(path);
    return true;
  } catch (const std::invalid_argument&) {
    return false;
  }
}

std::string VolumeFile::extension(VolumeFormat format) {
  switch (format) {
    case VolumeFormat::MetaImage:
      return "mha";
    case VolumeFormat::MetaImageDetached:
      return "mhd";
    case VolumeFormat::Nrrd:
      return "nrrd";
    case VolumeFormat::Nifti:
      return "nii";
    case VolumeFormat::NiftiGz:
      return "nii.gz";
  }
  return "";
}

VolumeFormat VolumeFile::parseFormat(const std::string& extension) {
  std::string e = HeaderText::lower(extension);
  if (!e.empty() && e[0] == '.') e.erase(0, 1);
  for (VolumeFormat f : {VolumeFormat::MetaImage, VolumeFormat::MetaImageDetached,
                         VolumeFormat::Nrrd, VolumeFormat::Nifti, VolumeFormat::NiftiGz})
    if (VolumeFile::extension(f) == e) return f;
  throw std::invalid_argument("unknown volume format '" + extension +
                              "' (expected mha, mhd, nrrd, nii or nii.gz)");
}

VolumeStack VolumeFile::read(const std::string& path, NanPolicy nan) {
  const VolumeFormat format = formatOf(path);
  RawFile::requireFile(path);
  switch (format) {
    case VolumeFormat::MetaImage:
    case VolumeFormat::MetaImageDetached: {
      VolumeStack stack;
      stack.volumes.push_back(MetaImageFile::read(path, nan));
      return stack;
    }
    case VolumeFormat::Nrrd:
      return NrrdFile::read(path, nan);
    case VolumeFormat::Nifti:
    case VolumeFormat::NiftiGz:
      return NiftiFile::read(path, nan);
  }
  return {};
}

Volume VolumeFile::readVolume(const std::string& path, NanPolicy nan) {
  VolumeStack stack = read(path, nan);
  if (stack.volumes.size() != 1)
    throw std::invalid_argument(path + ": holds " + std::to_string(stack.volumes.size()) +
                                " phases, expected one 3D volume");
  return std::move(stack.volumes.front());
}

void VolumeFile::write(const std::vector<const Volume*>& volumes, const CardiacTiming& timing,
                       const std::string& path) {
  const VolumeFormat format = formatOf(path);
  checkWritable(volumes, timing, format, path);
  switch (format) {
    case VolumeFormat::MetaImage:
    case VolumeFormat::MetaImageDetached:
      MetaImageFile::write(*volumes.front(), path, format == VolumeFormat::MetaImageDetached);
      break;
    case VolumeFormat::Nrrd:
      NrrdFile::write(volumes, timing, path);
      break;
    case VolumeFormat::Nifti:
    case VolumeFormat::NiftiGz:
      NiftiFile::write(volumes, timing, path);
      break;
  }
}

void VolumeFile::write(const Volume& volume, const std::string& path) {
  write(std::vector<const Volume*>{&volume}, CardiacTiming{}, path);
}

}  // namespace cardio
