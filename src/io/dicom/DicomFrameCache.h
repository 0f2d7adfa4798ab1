#pragma once
// Decoded multi-frame files shared by the phases of one import. An Enhanced CT file often holds
// every phase of a study: decoded per phase, it would be decoded once for each. Here each file is
// decoded once, when its first plane is asked for, and released once the stacks have taken its
// last plane, so at most the files still in use are held.
#include <cstddef>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include <vtkImageData.h>
#include <vtkSmartPointer.h>

#include "io/dicom/DicomStackGeometry.h"

namespace cardio {

class DicomFrameCache {
 public:
  using Decoder = std::function<vtkSmartPointer<vtkImageData>()>;

  // Counts the planes each multi-frame file gives the stacks; a cache built without the stacks
  // keeps every file until it goes.
  DicomFrameCache() = default;
  explicit DicomFrameCache(const std::vector<DicomStack>& stacks);

  // The decoded file holding plane `s`, decoded by `decode` if not held.
  vtkImageData* image(const DicomSlice& s, const Decoder& decode);
  // Plane `s` has been copied out; after its file's last plane, the file is released.
  void taken(const DicomSlice& s);
  std::size_t decodes() const { return decodes_; }

 private:
  std::map<std::string, vtkSmartPointer<vtkImageData>> images_;
  std::map<std::string, std::size_t> planesLeft_;
  std::size_t decodes_ = 0;
};

}  // namespace cardio
