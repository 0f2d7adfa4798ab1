#pragma once
// One phase's slices as a regular 3D grid in LPS: sorted by position projected on the slice
// normal (row x column direction; never by InstanceNumber or file name, so head-first and
// feet-first stacks both come out with k along the normal), origin at the first slice, spacing
// from PixelSpacing and the median distance between slices. Refuses, naming the files and
// positions: planes without position/orientation, differing orientation, pixel spacing or matrix
// within the phase, two slices at one position, a gap or uneven spacing (unless asked to
// resample it to the median spacing), gantry tilt (slices shifted sideways as the stack
// advances), with the tilt angle, unless asked to rectify it. A lone image without a plane
// (a secondary capture) is placed at the origin, axes along LPS, with a warning.
#include <string>
#include <vector>

#include "core/VolumeGeometry.h"
#include "io/dicom/DicomSlice.h"

namespace cardio {

struct DicomStack {
  std::vector<const DicomSlice*> slices;  // in k order
  VolumeGeometry geometry;
  std::string warning;  // what was assumed or resampled, when something was
  // Resampled stacks only: each slice's distance from the first along the normal (mm); the
  // geometry then holds planes at the median spacing over the same extent.
  std::vector<double> sourceOffsets;
  // Tilted stacks only (rectifyTilt): the tilt, and how the slices advance per mm along the
  // normal (the normal plus the sideways shift: the third column of the sheared volume matrix
  // vtkDICOMCTRectifier takes); the geometry is the first slice's plane with the spacing along
  // the normal, which the rectified volume refines (DicomPixelReader).
  double tiltDegrees = 0.0;
  Vec3 stackAxis{0, 0, 1};
};

class DicomStackGeometry {
 public:
  // `what` names the phase in messages ("phase 30 %"). With `resampleGaps`, uneven spacing (a
  // missing slice, a gap) is accepted with a warning and the stack marked for resampling.
  // With `rectifyTilt`, a tilted stack is accepted with a warning and marked for rectification.
  static DicomStack build(std::vector<const DicomSlice*> slices, const std::string& what,
                          bool resampleGaps = false, bool rectifyTilt = false);
};

}  // namespace cardio
