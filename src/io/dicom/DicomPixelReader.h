#pragma once
// Decodes one phase's slices (vtkDICOMReader, which hands compressed transfer syntaxes to GDCM)
// in the stack's order and applies each slice's own RescaleSlope/Intercept, so the volume holds
// int16 HU whatever the stored type (signed or unsigned, 8, 12 or 16 bits stored). An image
// GDCM reports an error on is refused, even where it hands back pixels (a failed JPEG 2000
// decode comes back as zeros).
#include <cstddef>

#include "core/Volume.h"
#include "io/dicom/DicomFrameCache.h"
#include "io/dicom/DicomStackGeometry.h"

namespace cardio {

struct DicomPixels {
  Volume volume;
  std::size_t clampedVoxels = 0;  // HU outside int16, clamped
};

class DicomPixelReader {
 public:
  // Throws std::invalid_argument naming the file that cannot be decoded. Multi-frame files come
  // from `frames`, shared by the phases of one import, so each is decoded once.
  static DicomPixels read(const DicomStack& stack, DicomFrameCache& frames);
  static DicomPixels read(const DicomStack& stack);
};

}  // namespace cardio
