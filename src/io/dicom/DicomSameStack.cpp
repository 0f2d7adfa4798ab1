#include "io/dicom/DicomSameStack.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "core/Vec3.h"

namespace cardio {
namespace {

constexpr double kTolerance = DicomSameStack::kToleranceMm;

// The largest distance between the two grids' points origin + sum_c n_c * step_c over the
// corners of the index box (the distance is convex in the index, so a corner holds it).
double largestShift(const Vec3& originShift, const std::vector<Vec3>& stepShift) {
  double largest = 0.0;
  for (unsigned corner = 0; corner < (1u << stepShift.size()); ++corner) {
    Vec3 d = originShift;
    for (std::size_t c = 0; c < stepShift.size(); ++c)
      if (corner & (1u << c)) d = add(d, stepShift[c]);
    largest = std::max(largest, norm(d));
  }
  return largest;
}

std::string text(const Vec3& v) {
  std::ostringstream s;
  s << "(" << v[0] << ", " << v[1] << ", " << v[2] << ")";
  return s.str();
}

}  // namespace

std::string DicomSameStack::planeDifference(const DicomSlice& a, const DicomSlice& b) {
  if (a.studyUid != b.studyUid) return "StudyInstanceUID";
  if (a.frameOfReferenceUid != b.frameOfReferenceUid) return "FrameOfReferenceUID";
  if (a.rows != b.rows || a.columns != b.columns) return "the matrix (Rows/Columns)";
  if (a.kernel != b.kernel) return "ConvolutionKernel";
  if (std::abs(a.sliceThickness - b.sliceThickness) > kTolerance) return "SliceThickness";
  const double across = a.columns - 1, down = a.rows - 1;
  // Spacing alone (a's directions), then spacing and directions together.
  const Vec3 spacingRow = scale(a.rowDirection, across * (a.columnSpacing - b.columnSpacing));
  const Vec3 spacingColumn = scale(a.columnDirection, down * (a.rowSpacing - b.rowSpacing));
  if (largestShift({0, 0, 0}, {spacingRow, spacingColumn}) > kTolerance) return "PixelSpacing";
  const Vec3 row = scale(
      sub(scale(a.rowDirection, a.columnSpacing), scale(b.rowDirection, b.columnSpacing)), across);
  const Vec3 column = scale(
      sub(scale(a.columnDirection, a.rowSpacing), scale(b.columnDirection, b.rowSpacing)), down);
  if (largestShift({0, 0, 0}, {row, column}) > kTolerance) return "ImageOrientationPatient";
  return "";
}

std::string DicomSameStack::gridDifference(const VolumeGeometry& a, const VolumeGeometry& b) {
  if (a.dimensions != b.dimensions) return "dimensions " + a.describe() + " vs " + b.describe();
  std::vector<Vec3> steps;
  for (int c = 0; c < 3; ++c) {
    Vec3 shift;
    for (int r = 0; r < 3; ++r)
      shift[r] = (a.direction[r][c] * a.spacing[c] - b.direction[r][c] * b.spacing[c]) *
                 (a.dimensions[c] - 1);
    steps.push_back(shift);
  }
  if (largestShift(sub(a.origin, b.origin), steps) <= kTolerance) return "";
  if (norm(sub(a.origin, b.origin)) > kTolerance)
    return "origin " + text(a.origin) + " vs " + text(b.origin);
  for (int c = 0; c < 3; ++c)
    if ((a.dimensions[c] - 1) * std::abs(a.spacing[c] - b.spacing[c]) > kTolerance)
      return "spacing " + a.describe() + " vs " + b.describe();
  return "orientation (direction matrix)";
}

bool DicomSameStack::samePosition(double a, double b) { return std::abs(a - b) < kTolerance; }

}  // namespace cardio
