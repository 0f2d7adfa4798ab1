#include "io/dicom/DicomPixelReader.h"

#include <vtkDICOMCTRectifier.h>
#include <vtkDICOMReader.h>
#include <vtkMatrix4x4.h>
#include <vtkDICOMUtilities.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>

#include <gdcmTrace.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "core/PaddingHu.h"
#include "io/VtkErrorLog.h"

namespace cardio {
namespace {

// GDCM prints its warnings and errors on std::cerr: while decoding, warnings are dropped and
// errors kept for the report.
class GdcmMessages {
 public:
  GdcmMessages() {
    gdcm::Trace::WarningOff();
    gdcm::Trace::SetErrorStream(errors_);
  }
  ~GdcmMessages() { gdcm::Trace::SetErrorStream(std::cerr); }
  GdcmMessages(const GdcmMessages&) = delete;
  GdcmMessages& operator=(const GdcmMessages&) = delete;
  // "Error: In <file>, line <n>, function <f>\n<message>" -> "<message>; ..."
  std::string text() const {
    std::istringstream in(errors_.str());
    std::string out;
    for (std::string line; std::getline(in, line);)
      if (!line.empty() && line.rfind("Error: In ", 0) != 0)
        out += (out.empty() ? "" : "; ") + line;
    return out;
  }

 private:
  std::ostringstream errors_;
};

std::string syntaxName(const std::string& uid) {
  const char* name = vtkDICOMUtilities::GetUIDName(uid.c_str());
  return name && *name ? std::string(name) + " " + uid : uid;
}

// Reads `files` as stored values, one plane per frame, in the order given; `expected` is what
// the headers promise (columns, rows, planes).
vtkSmartPointer<vtkImageData> decode(const std::vector<std::string>& files, const std::string& what,
                                     const std::string& transferSyntax,
                                     const std::array<int, 3>& expected) {
  vtkNew<vtkStringArray> names;
  for (const std::string& f : files) names->InsertNextValue(f);
  vtkNew<vtkDICOMReader> reader;
  VtkErrorLog errors;
  errors.watch(reader);
  const GdcmMessages gdcm;
  reader->SetFileNames(names);
  reader->SortingOff();
  reader->AutoRescaleOff();
  reader->SetMemoryRowOrderToFileNative();
  reader->Update();
  errors.throwIfAny(what);
  if (reader->GetErrorCode() != 0 || !gdcm.text().empty())
    throw std::invalid_argument(what + ": pixel data cannot be decoded (transfer syntax " +
                                syntaxName(transferSyntax) + ")" +
                                (gdcm.text().empty() ? "" : ": GDCM: " + gdcm.text()));
  vtkSmartPointer<vtkImageData> image = reader->GetOutput();
  const int* d = image->GetDimensions();
  if (d[0] != expected[0] || d[1] != expected[1] || d[2] < expected[2])
    throw std::invalid_argument(
        what + ": decoded " + std::to_string(d[0]) + "x" + std::to_string(d[1]) + "x" +
        std::to_string(d[2]) + " pixels where the headers say " + std::to_string(expected[0]) +
        "x" + std::to_string(expected[1]) + "x" + std::to_string(expected[2]));
  if (image->GetNumberOfScalarComponents() != 1)
    throw std::invalid_argument(what + ": not a grayscale image (" +
                                std::to_string(image->GetNumberOfScalarComponents()) +
                                " components)");
  return image;
}

// Stored values to HU: padding (the slice's PixelPaddingValue range, in stored values) becomes
// kPaddingHu; the rest is rescaled and clamped to [-32767, 32767], leaving -32768 to padding.
template <typename T>
std::size_t rescalePlane(const T* stored, std::size_t count, const DicomSlice& s, int16_t* hu) {
  std::size_t clamped = 0;
  const long low = s.padding ? s.padding->first : 1, high = s.padding ? s.padding->second : 0;
  for (std::size_t n = 0; n < count; ++n) {
    if (stored[n] >= low && stored[n] <= high) {
      hu[n] = kPaddingHu;
      continue;
    }
    double v = std::round(stored[n] * s.rescaleSlope + s.rescaleIntercept);
    if (v < kPaddingHu + 1.0 || v > 32767.0) {
      v = v < 0 ? kPaddingHu + 1.0 : 32767.0;
      ++clamped;
    }
    hu[n] = static_cast<int16_t>(v);
  }
  return clamped;
}

std::size_t rescale(vtkImageData* image, int plane, const DicomSlice& s, std::size_t count,
                    int16_t* hu) {
  const void* p = image->GetScalarPointer(0, 0, plane);
  switch (image->GetScalarType()) {
    case VTK_SHORT:
      return rescalePlane(static_cast<const short*>(p), count, s, hu);
    case VTK_UNSIGNED_SHORT:
      return rescalePlane(static_cast<const unsigned short*>(p), count, s, hu);
    case VTK_CHAR:
    case VTK_SIGNED_CHAR:
      return rescalePlane(static_cast<const signed char*>(p), count, s, hu);
    case VTK_UNSIGNED_CHAR:
      return rescalePlane(static_cast<const unsigned char*>(p), count, s, hu);
    case VTK_INT:
      return rescalePlane(static_cast<const int*>(p), count, s, hu);
    case VTK_UNSIGNED_INT:
      return rescalePlane(static_cast<const unsigned int*>(p), count, s, hu);
    default:
      throw std::invalid_argument(s.name() + ": unsupported pixel type " +
                                  std::string(image->GetScalarTypeAsString()));
  }
}

// The planes of a stack with gaps, linearly interpolated onto the stack's regular spacing.
Volume resampleAlongNormal(const Volume& source, const DicomStack& stack) {
  Volume out(stack.geometry);
  const std::vector<double>& offsets = stack.sourceOffsets;
  const std::size_t plane =
      static_cast<std::size_t>(source.dimensions()[0]) * source.dimensions()[1];
  std::size_t i = 0;
  for (int k = 0; k < stack.geometry.dimensions[2]; ++k) {
    const double z = std::min(k * stack.geometry.spacing[2], offsets.back());
    while (i + 2 < offsets.size() && offsets[i + 1] < z) ++i;
    const double w = std::clamp((z - offsets[i]) / (offsets[i + 1] - offsets[i]), 0.0, 1.0);
    const int16_t* a = source.data() + i * plane;
    const int16_t* b = a + plane;
    int16_t* o = out.data() + static_cast<std::size_t>(k) * plane;
    for (std::size_t n = 0; n < plane; ++n)
      o[n] = isPadding(a[n]) || isPadding(b[n])
                 ? (w < 0.5 ? a[n] : b[n])  // padding is not blended into tissue
                 : static_cast<int16_t>(std::lround((1.0 - w) * a[n] + w * b[n]));
  }
  return out;
}

// A tilted stack (planes sheared along the stacking direction) resampled by vtk-dicom's
// rectifier onto planes perpendicular to the normal; the geometry is the rectifier's.
Volume rectifyVoxels(const Volume& source, const DicomStack& stack) {
  const VolumeGeometry& g = stack.geometry;
  vtkNew<vtkImageData> image;
  image->SetDimensions(g.dimensions[0], g.dimensions[1], source.dimensions()[2]);
  image->SetSpacing(g.spacing[0], g.spacing[1], g.spacing[2]);
  image->AllocateScalars(VTK_SHORT, 1);
  std::memcpy(image->GetScalarPointer(), source.data(), source.voxelCount() * sizeof(int16_t));
  vtkNew<vtkMatrix4x4> volumeMatrix;
  for (int r = 0; r < 3; ++r) {
    volumeMatrix->SetElement(r, 0, g.direction[r][0]);
    volumeMatrix->SetElement(r, 1, g.direction[r][1]);
    volumeMatrix->SetElement(r, 2, stack.stackAxis[r]);
    volumeMatrix->SetElement(r, 3, g.origin[r]);
  }
  vtkNew<vtkDICOMCTRectifier> rectifier;
  VtkErrorLog errors;
  errors.watch(rectifier);
  rectifier->SetInputData(image);
  rectifier->SetVolumeMatrix(volumeMatrix);
  rectifier->Update();
  errors.throwIfAny(stack.slices.front()->file);
  vtkImageData* out = rectifier->GetOutput();
  vtkMatrix4x4* m = rectifier->GetRectifiedMatrix();
  VolumeGeometry rg;
  out->GetDimensions(rg.dimensions.data());
  out->GetSpacing(rg.spacing.data());
  double local[4] = {out->GetOrigin()[0], out->GetOrigin()[1], out->GetOrigin()[2], 1.0}, world[4];
  m->MultiplyPoint(local, world);
  for (int r = 0; r < 3; ++r) {
    rg.origin[r] = world[r];
    for (int c = 0; c < 3; ++c) rg.direction[r][c] = m->GetElement(r, c);
  }
  Volume v(rg);
  std::memcpy(v.data(), out->GetScalarPointer(), v.voxelCount() * sizeof(int16_t));
  return v;
}

// Padding takes no part in the windowed-sinc resampling: it is rectified as air, and where its
// own rectified mask passes one half, the voxel is padding again.
Volume rectify(const Volume& source, const DicomStack& stack) {
  const int16_t* d = source.data();
  if (std::none_of(d, d + source.voxelCount(), isPadding)) return rectifyVoxels(source, stack);
  Volume air = source, mask(source.geometry(), 0);
  for (std::size_t n = 0; n < source.voxelCount(); ++n)
    if (isPadding(d[n])) {
      air.data()[n] = -1024;
      mask.data()[n] = 1000;
    }
  Volume out = rectifyVoxels(air, stack);
  const Volume padded = rectifyVoxels(mask, stack);
  for (std::size_t n = 0; n < out.voxelCount(); ++n)
    if (padded.data()[n] > 500) out.data()[n] = kPaddingHu;
  return out;
}

}  // namespace

DicomPixels DicomPixelReader::read(const DicomStack& stack) {
  DicomFrameCache frames;
  return read(stack, frames);
}

DicomPixels DicomPixelReader::read(const DicomStack& stack, DicomFrameCache& frames) {
  VolumeGeometry g = stack.geometry;
  g.dimensions[2] = static_cast<int>(stack.slices.size());
  DicomPixels out{Volume(g), 0};
  const std::size_t plane = static_cast<std::size_t>(g.dimensions[0]) * g.dimensions[1];
  bool multiFrame = false;
  for (const DicomSlice* s : stack.slices) multiFrame |= s->frames > 1;
  if (!multiFrame) {
    // The usual export: one reader over the phase's files, already in stacking order.
    std::vector<std::string> files;
    for (const DicomSlice* s : stack.slices) files.push_back(s->file);
    const std::string what = files.front() + (files.size() > 1 ? " ... " + files.back() : "");
    vtkSmartPointer<vtkImageData> image =
        decode(files, what, stack.slices.front()->transferSyntaxUid,
               {g.dimensions[0], g.dimensions[1], static_cast<int>(files.size())});
    for (std::size_t k = 0; k < stack.slices.size(); ++k)
      out.clampedVoxels += rescale(image, static_cast<int>(k), *stack.slices[k], plane,
                                   out.volume.data() + k * plane);
    if (!stack.sourceOffsets.empty()) out.volume = resampleAlongNormal(out.volume, stack);
    if (stack.tiltDegrees > 0) out.volume = rectify(out.volume, stack);
    return out;
  }
  // Multi-frame files: each decoded once for all phases, its frames placed where the stack puts
  // them.
  for (std::size_t k = 0; k < stack.slices.size(); ++k) {
    const DicomSlice& s = *stack.slices[k];
    vtkImageData* image = frames.image(s, [&] {
      return decode({s.file}, s.file, s.transferSyntaxUid,
                    {g.dimensions[0], g.dimensions[1], s.frames});
    });
    out.clampedVoxels += rescale(image, s.frame, s, plane, out.volume.data() + k * plane);
    frames.taken(s);
  }
  if (!stack.sourceOffsets.empty()) out.volume = resampleAlongNormal(out.volume, stack);
  if (stack.tiltDegrees > 0) out.volume = rectify(out.volume, stack);
  return out;
}

}  // namespace cardio
