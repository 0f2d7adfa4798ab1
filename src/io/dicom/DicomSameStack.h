#pragma once
// The one answer to "is this the same stack?" on DICOM import, with one tolerance: two image
// planes may belong to one 4D stack, two phases' grids are one grid, and two positions along the
// normal are one position, when no pixel or voxel centre moves by more than kToleranceMm between
// them. Matrix, study, frame of reference and kernel must be equal. Positions as written are
// rounded (DicomSlice::positionRounding); where positions are compared, that rounding is added
// (DicomStackGeometry), the tolerance is not widened for everyone.
#include <string>

#include "core/VolumeGeometry.h"
#include "io/dicom/DicomSlice.h"

namespace cardio {

class DicomSameStack {
 public:
  // 0.01 mm: 1/20 of the finest CT pixel (0.2 mm), so nothing visible moves; 25 times the error
  // of direction cosines and spacings written to 6 decimals across a 512-pixel plane (4e-4 mm),
  // so one acquisition's series written by different tools still match.
  static constexpr double kToleranceMm = 0.01;

  // Empty when `a` and `b` may lie in one stack: same study, FrameOfReferenceUID, Rows/Columns,
  // ConvolutionKernel, SliceThickness within the tolerance, and b's in-plane grid, laid from a's
  // first pixel, within the tolerance of a's at every pixel. Else the attribute that differs
  // ("PixelSpacing", "ImageOrientationPatient", ...), for messages.
  static std::string planeDifference(const DicomSlice& a, const DicomSlice& b);
  // Empty when grids `a` and `b` are one grid: same dimensions and every voxel centre within the
  // tolerance. Else what differs, with both values.
  static std::string gridDifference(const VolumeGeometry& a, const VolumeGeometry& b);
  // Positions along the stack normal (mm) that are one position.
  static bool samePosition(double a, double b);
};

}  // namespace cardio
