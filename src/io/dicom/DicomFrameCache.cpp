#include "io/dicom/DicomFrameCache.h"

namespace cardio {

DicomFrameCache::DicomFrameCache(const std::vector<DicomStack>& stacks) {
  for (const DicomStack& stack : stacks)
    for (const DicomSlice* s : stack.slices)
      if (s->frames > 1) ++planesLeft_[s->file];
}

vtkImageData* DicomFrameCache::image(const DicomSlice& s, const Decoder& decode) {
  auto it = images_.find(s.file);
  if (it == images_.end()) {
    it = images_.emplace(s.file, decode()).first;
    ++decodes_;
  }
  return it->second;
}

void DicomFrameCache::taken(const DicomSlice& s) {
  const auto left = planesLeft_.find(s.file);
  if (left != planesLeft_.end() && --left->second == 0) images_.erase(s.file);
}

}  // namespace cardio
