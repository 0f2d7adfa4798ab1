#pragma once
// The HU value that marks padding: voxels a scanner declared padding (DICOM PixelPaddingValue
// and PixelPaddingRangeLimit, e.g. outside the reconstructed field of view), which are no
// tissue and no measurement. int16's minimum, -32768: no real CT value comes near it (air is
// -1000, scanners' own padding values sit at -2000 to -3024 HU), so a single value marks it in
// every volume format without a separate mask, and every transfer function and window, all of
// which start at or above -1024 HU, already shows it as nothing. The DICOM reader clamps real HU
// to -32767 and above, so there the value means padding only; a volume file from another tool
// holding -32768 is taken to mean the same. Statistics and histograms skip it (isPadding).
#include <cstdint>

namespace cardio {

constexpr int16_t kPaddingHu = -32768;

inline bool isPadding(int16_t hu) { return hu == kPaddingHu; }

}  // namespace cardio
