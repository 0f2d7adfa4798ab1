#pragma once
// HU statistics of an ellipse or polygon ROI over a resliced image (the MPR view's HU image).
//
// The rule: a pixel counts when it is inside the volume (SliceImage::inside; padding never
// counts) and its centre, ReslicePlane::pixelCentre(x, y), lies inside the ROI:
//   ellipse  u² + v² <= 1, u and v the centre's coordinates along the semi-axes over their
//            lengths (the boundary counts);
//   polygon  the even-odd crossing rule in the plane, edges half-open (for an axis-aligned
//            rectangle its left and bottom edges count, its right and top edges do not).
// The ROI must lie in the image's plane: parallel to it (|cos| of the normals' angle >= 1 -
// 1e-6) and within half the smaller pixel spacing of it along the normal.
// areaMm2 is the counted pixels' area, pixels * spacingX * spacingY; against the ROI's own
// area A (roiAreaMm2) it differs by at most the area of the band within one pixel diagonal d of
// the outline: |areaMm2 - A| <= 2 P d + pi d² (P the perimeter), since only pixels that the
// outline crosses can be counted wrongly and all of them lie in that band.
#include <cstddef>

#include "core/workspace/Measurement.h"
#include "core/mpr/ReslicePlane.h"
#include "core/mpr/SliceImage.h"

namespace cardio {

struct RoiStatistics {
  double meanHu = 0, sdHu = 0, minHu = 0, maxHu = 0;  // sd: population standard deviation
  double areaMm2 = 0;
  std::size_t pixels = 0;  // all zero when no pixel counts
};

// Throws std::invalid_argument for a measurement that is not a valid ROI, an image whose size
// is not the plane's, or an ROI not in the plane (saying how far off it is).
RoiStatistics roiStatistics(const Measurement& roi, const ReslicePlane& plane,
                            const SliceImage& hu);

// A square plane through the ROI that covers it, at `spacingMm` (for statistics when no view
// shows the ROI's plane): centred on the ellipse's centre or the polygon's vertex mean, `right`
// along the first semi-axis or the first edge, normal the ROI's. Throws std::invalid_argument
// for an invalid ROI or a spacing that is not positive.
ReslicePlane roiPlane(const Measurement& roi, double spacingMm);

}  // namespace cardio
