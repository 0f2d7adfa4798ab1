#pragma once
// A resliced image as a one-slice MetaImage (.mha): float HU (MET_FLOAT, no window applied) with
// the plane's geometry, so a viewer puts it where it lies in the patient: Offset is the centre
// of pixel (0, 0), ElementSpacing the pixel spacing and the slab thickness (the pixel spacing
// along x for a thin plane), TransformMatrix the columns right, up, normal.
#include <string>

#include "core/mpr/ReslicePlane.h"
#include "core/mpr/SliceImage.h"

namespace cardio {

class SliceMetaImageFile {
 public:
  // Throws std::runtime_error naming the file when it cannot be written, std::invalid_argument
  // when the image's size is not the plane's.
  static void write(const SliceImage& image, const ReslicePlane& plane, double thicknessMm,
                    const std::string& path);
};

}  // namespace cardio
