#include "io/volume/NiftiFile.h"

#include <vtkImageData.h>
#include <vtkMatrix4x4.h>
#include <vtkNIFTIImageHeader.h>
#include <vtkNIFTIImageReader.h>
#include <vtkNIFTIImageWriter.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkShortArray.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "io/volume/GzipFile.h"
#include "io/volume/HeaderText.h"
#include "io/volume/RawFile.h"
#include "io/volume/VoxelType.h"
#include "io/VtkErrorLog.h"
#include "io/volume/VtkImageConversion.h"
#include "io/volume/VtkImageGeometry.h"

namespace cardio {

namespace {

using Text = HeaderText;

// NIfTI world space is RAS, ours (DICOM, ITK, NRRD "left-posterior-superior") is LPS.
constexpr double kRasToLps[3] = {-1.0, -1.0, 1.0};

bool orthonormal(const Mat3& m) {
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      double dot = 0;
      for (int r = 0; r < 3; ++r) dot += m[r][a] * m[r][b];
      if (std::abs(dot - (a == b ? 1.0 : 0.0)) > 1e-4) return false;
    }
  return true;
}

double determinant(const Mat3& m) {
  return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
         m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
         m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

bool equallySpaced(const std::vector<double>& percent) {
  const double n = static_cast<double>(percent.size());
  for (std::size_t k = 0; k < percent.size(); ++k)
    if (std::abs(percent[k] - 100.0 * k / n) > 1e-9) return false;
  return true;
}

std::size_t phaseCount(vtkNIFTIImageHeader* header, const std::string& path) {
  const vtkTypeInt64 nd = header->GetDim(0);
  if (nd < 2 || nd > 7)
    throw std::invalid_argument(path + ": impossible NIfTI dimension count " + std::to_string(nd));
  for (int a = 1; a <= nd; ++a)
    if (header->GetDim(a) < 1 || (a <= 3 && header->GetDim(a) > 65536))
      throw std::invalid_argument(path + ": impossible NIfTI dimensions (dim[" + std::to_string(a) +
                                  "] = " + std::to_string(header->GetDim(a)) + ")");
  for (int a = 5; a <= nd; ++a)
    if (header->GetDim(a) != 1)
      throw std::invalid_argument(path + ": NIfTI dim[" + std::to_string(a) +
                                  "] > 1 (vector voxels are not CT data)");
  return nd >= 4 ? static_cast<std::size_t>(header->GetDim(4)) : 1;
}

// Throws unless the file (inflated, for .nii.gz) holds the voxels the header describes.
void checkSize(vtkNIFTIImageHeader* header, std::size_t phases, const VoxelType& type,
               const std::string& path) {
  std::uint64_t voxels = phases;
  std::vector<int> sizes;
  for (int a = 1; a <= 3; ++a) {
    voxels *= static_cast<std::uint64_t>(header->GetDim(a) > 0 ? header->GetDim(a) : 1);
    sizes.push_back(static_cast<int>(header->GetDim(a)));
  }
  if (phases > 1) sizes.push_back(static_cast<int>(phases));
  const std::uint64_t offset =
      static_cast<std::uint64_t>(std::max<vtkTypeInt64>(0, header->GetVoxOffset()));
  const std::uint64_t needed = voxels * type.bytes;
  const std::string layout =
      Text::layout(sizes, "datatype " + std::to_string(header->GetDataType()));
  const bool gz = Text::endsWith(Text::lower(path), ".gz");
  const std::uint64_t size = gz ? GzipFile::inflate(path, 0, offset + needed) : RawFile::size(path);
  RawFile::requireBytes(path, size > offset ? size - offset : 0, needed, layout);
}

// The sform when it is a rotation (pixdim factored out), else the qform, else none.
vtkMatrix4x4* orientation(vtkNIFTIImageReader* reader) {
  if (vtkMatrix4x4* s = reader->GetSFormMatrix()) {
    Mat3 m;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) m[r][c] = s->GetElement(r, c);
    if (orthonormal(m)) return s;
  }
  return reader->GetQFormMatrix();
}

VolumeGeometry geometry(vtkNIFTIImageReader* reader, vtkImageData* image) {
  VolumeGeometry g;
  int dims[3];
  double spacing[3], origin[3];
  image->GetDimensions(dims);
  image->GetSpacing(spacing);
  image->GetOrigin(origin);
  for (int a = 0; a < 3; ++a) {
    g.dimensions[a] = dims[a];
    g.spacing[a] = std::abs(spacing[a]);
    g.origin[a] = origin[a];
  }
  if (vtkMatrix4x4* m = orientation(reader)) {
    // world_RAS = M (origin_vtk + spacing * ijk) + t; LPS flips x and y.
    for (int r = 0; r < 3; ++r) {
      double o = m->GetElement(r, 3);
      for (int c = 0; c < 3; ++c) {
        o += m->GetElement(r, c) * origin[c];
        g.direction[r][c] = kRasToLps[r] * m->GetElement(r, c);
      }
      g.origin[r] = kRasToLps[r] * o;
    }
  }
  if (reader->GetQFac() < 0) {
    // VTK slice K is file slice n-1-K: move the origin to file slice 0 and flip the k axis.
    for (int r = 0; r < 3; ++r) {
      g.origin[r] += g.direction[r][2] * g.spacing[2] * (g.dimensions[2] - 1);
      g.direction[r][2] = -g.direction[r][2];
    }
  }
  return g;
}

void reverseSlices(Volume& volume) {
  const auto& d = volume.dimensions();
  const std::size_t slice = static_cast<std::size_t>(d[0]) * d[1];
  int16_t* v = volume.data();
  for (int lo = 0, hi = d[2] - 1; lo < hi; ++lo, --hi)
    std::swap_ranges(v + lo * slice, v + (lo + 1) * slice, v + hi * slice);
}

// Our R-R timing in the 80-character description: "cardio4d rr_interval_ms=X [rr_percent=a,b]".
CardiacTiming timing(vtkNIFTIImageHeader* header, std::size_t phases, const std::string& path) {
  CardiacTiming t;
  std::istringstream in(header->GetDescrip() ? header->GetDescrip() : "");
  std::string word;
  if (!(in >> word) || word != "cardio4d") return t;
  while (in >> word) {
    const auto eq = word.find('=');
    const std::string key = word.substr(0, eq),
                      value = eq == std::string::npos ? "" : word.substr(eq + 1);
    if (key == "rr_interval_ms") t.rrIntervalMs = Text::number(value, path, "rr_interval_ms");
    if (key == "rr_percent") {
      std::string list = value;
      std::replace(list.begin(), list.end(), ',', ' ');
      t.rrPercent = Text::numbers(list, phases, path, "rr_percent");
    }
  }
  return t;
}

std::string description(std::size_t phases, const CardiacTiming& timing, const std::string& path) {
  if (phases < 2) return "cardio4d";
  std::string d = "cardio4d";
  if (timing.rrIntervalMs) d += " rr_interval_ms=" + Text::shortest(*timing.rrIntervalMs);
  if (!timing.rrPercent.empty() && !equallySpaced(timing.rrPercent)) {
    std::string list;
    for (double p : timing.rrPercent) list += (list.empty() ? "" : ",") + Text::shortest(p);
    d += " rr_percent=" + list;
  }
  if (d.size() > 79)
    throw std::invalid_argument(path + ": NIfTI's 80-character description cannot hold " +
                                std::to_string(phases) +
                                " unequally spaced R-R positions; save as .nrrd or a folder");
  return d;
}

// The phases interleaved as the components of one image, as VTK writes a NIfTI time axis. VTK
// data coordinates are spacing * ijk (origin 0, no direction); the matrices carry the rest.
vtkSmartPointer<vtkImageData> interleaved(const std::vector<const Volume*>& volumes) {
  const VolumeGeometry& g = volumes.front()->geometry();
  const std::size_t n = volumes.size(), voxels = g.voxelCount();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(g.dimensions[0], g.dimensions[1], g.dimensions[2]);
  image->SetSpacing(g.spacing.data());
  auto scalars = vtkSmartPointer<vtkShortArray>::New();
  scalars->SetNumberOfComponents(static_cast<int>(n));
  scalars->SetNumberOfTuples(static_cast<vtkIdType>(voxels));
  short* out = scalars->GetPointer(0);
  for (std::size_t k = 0; k < n; ++k) {
    const int16_t* in = volumes[k]->data();
    for (std::size_t v = 0; v < voxels; ++v) out[v * n + k] = in[v];
  }
  image->GetPointData()->SetScalars(scalars);
  return image;
}

}  // namespace

VolumeStack NiftiFile::read(const std::string& path, NanPolicy nan) {
  vtkNew<vtkNIFTIImageReader> reader;
  VtkErrorLog log;
  log.watch(reader);
  reader->SetFileName(path.c_str());
  reader->TimeAsVectorOn();
  reader->UpdateInformation();
  log.throwIfAny(path);
  vtkNIFTIImageHeader* header = reader->GetNIFTIHeader();
  const std::size_t phases = phaseCount(header, path);
  checkSize(header, phases, VoxelType::nifti(header->GetDataType(), path), path);
  reader->Update();
  log.throwIfAny(path);
  vtkImageData* image = reader->GetOutput();
  const int components = image->GetNumberOfScalarComponents();
  if (static_cast<std::size_t>(components) != phases)
    throw std::invalid_argument(path + ": VTK read " + std::to_string(components) +
                                " values per voxel for " + std::to_string(phases) + " phases");
  VtkImageGeometry::apply(image, geometry(reader, image));
  VoxelRescale rescale;
  if (std::isfinite(header->GetSclSlope()) && header->GetSclSlope() != 0)
    rescale = {header->GetSclSlope(), header->GetSclInter()};

  VolumeStack stack;
  stack.timing = timing(header, phases, path);
  for (std::size_t k = 0; k < phases; ++k) {
    stack.volumes.push_back(fromVtkImageComponent(
        image, static_cast<int>(k), VolumeStack::phaseSource(path, k, phases), rescale, nan));
    if (reader->GetQFac() < 0) reverseSlices(stack.volumes.back());
  }
  return stack;
}

void NiftiFile::write(const std::vector<const Volume*>& volumes, const CardiacTiming& timing,
                      const std::string& path) {
  const VolumeGeometry& g = volumes.front()->geometry();
  const std::size_t n = volumes.size();
  vtkNew<vtkMatrix4x4> toRas;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) toRas->SetElement(r, c, kRasToLps[r] * g.direction[r][c]);
    toRas->SetElement(r, 3, kRasToLps[r] * g.origin[r]);
  }
  vtkNew<vtkNIFTIImageWriter> writer;
  VtkErrorLog log;
  log.watch(writer);
  // The sform keeps any orthonormal direction; the qform (a quaternion) only a proper rotation,
  // so a mirrored direction is written as sform only (VTK then sets qfac = -1 itself).
  writer->SetSFormMatrix(toRas);
  if (determinant(g.direction) > 0) writer->SetQFormMatrix(toRas);
  if (n > 1) {
    writer->SetTimeDimension(static_cast<int>(n));
    writer->SetTimeSpacing(timing.rrIntervalMs ? *timing.rrIntervalMs / n : 1.0);
  }
  writer->SetDescription(description(n, timing, path).c_str());
  writer->SetFileName(path.c_str());
  writer->SetInputData(interleaved(volumes));
  writer->Write();
  log.throwIfAny(path);
  if (writer->GetErrorCode() != 0 || !std::filesystem::is_regular_file(path))
    throw std::invalid_argument(path + ": cannot write NIfTI file");
}

}  // namespace cardio
