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
#include <string>

#include "core/Volume.h"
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

// A square plane through the ROI that covers it, at `spacingMm`: centred on the ellipse's
// centre or the polygon's vertex mean, `right` along the first semi-axis or the first edge,
// normal the ROI's. Throws std::invalid_argument for an invalid ROI or a spacing that is not
// positive.
ReslicePlane roiPlane(const Measurement& roi, double spacingMm);

// The plane an ROI's HU statistics are taken on, for a volume of `geometry`:
//   the ROI parallel to a voxel plane (its normal along a voxel axis within |cos| 1 - 1e-6, the
//   axes orthogonal): the voxel grid itself, pixel centres at the voxel centres' projections onto
//   the ROI's plane, the two in-plane voxel spacings (an ROI on a voxel plane then counts the
//   voxels whose centres lie inside it, with their own HU);
//   any other ROI: roiPlane(roi, the smallest voxel spacing).
// Throws std::invalid_argument for an invalid ROI.
ReslicePlane roiPlane(const Measurement& roi, const VolumeGeometry& geometry);

// THE HU statistics of an ROI: what the measurement panel, the report and the SR give. Over
// roiPlane(roi, volume's geometry), resliced thin and trilinear (core/mpr/Reslicer) through
// `volume`: the volume of the ROI's own phase (an all-phases ROI: roiPhase). Never the image on
// screen, which may be a slab, a blend of two phases or zoomed pixels.
RoiStatistics roiHuStatistics(const Measurement& roi, const Volume& volume);
// The one text of those statistics (the report's cell, the panel's list and its summary):
// "mean 412.3 ± 15.1 HU, min 380.0 HU, max 450.0 HU, area 78.5 mm² (52 pixels at phase 1)",
// ", the phase shown" added for an all-phases ROI; the area is the ROI's own (roiAreaMm2). With
// no pixel: "area 78.5 mm²; outside the volume: no statistics".
std::string roiStatisticsText(const Measurement& roi, const RoiStatistics& stats,
                              std::size_t phase);
// The phase whose volume roiHuStatistics takes: the ROI's own, or `shownPhase` (the phase the
// views show: the nearest one while they interpolate in time) for an all-phases ROI.
std::size_t roiPhase(const Measurement& roi, std::size_t shownPhase);

}  // namespace cardio
