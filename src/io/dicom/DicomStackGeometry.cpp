#include "io/dicom/DicomStackGeometry.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/Vec3.h"
#include "io/dicom/DicomSameStack.h"

namespace cardio {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTiltToleranceDeg = 0.01;

std::string text(const Vec3& v) {
  std::ostringstream s;
  s << "(" << v[0] << ", " << v[1] << ", " << v[2] << ")";
  return s.str();
}

void checkPlanes(const std::vector<const DicomSlice*>& slices, const std::string& what) {
  const DicomSlice& first = *slices.front();
  for (const DicomSlice* s : slices) {
    if (!s->hasPlane)
      throw std::invalid_argument(s->name() +
                                  ": no ImagePositionPatient/ImageOrientationPatient, "
                                  "so it cannot be placed in a volume");
    const std::string differs = DicomSameStack::planeDifference(first, *s);
    if (differs.empty()) continue;
    std::string values;
    if (differs == "ImageOrientationPatient")
      values = " " + text(first.rowDirection) + text(first.columnDirection) + " vs " +
               text(s->rowDirection) + text(s->columnDirection) + ",";
    throw std::invalid_argument(what + ": " + differs + values + " differs between " +
                                first.name() + " and " + s->name());
  }
}

double medianStep(const std::vector<double>& d) {
  std::vector<double> steps;
  for (std::size_t i = 1; i < d.size(); ++i) steps.push_back(d[i] - d[i - 1]);
  std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
  return steps[steps.size() / 2];
}

// How far a position as written may be from the true one along `axis`: each component is off by
// at most its rounding.
double roundingAlong(const DicomSlice& s, const Vec3& axis) {
  return std::abs(axis[0]) * s.positionRounding[0] + std::abs(axis[1]) * s.positionRounding[1] +
         std::abs(axis[2]) * s.positionRounding[2];
}

double largestRounding(const std::vector<const DicomSlice*>& s, const Vec3& axis) {
  double largest = 0.0;
  for (const DicomSlice* slice : s) largest = std::max(largest, roundingAlong(*slice, axis));
  return largest;
}

std::string roundingText(double rounding) {
  std::ostringstream m;
  m << "written to +-" << rounding << " mm";
  return m.str();
}

// Refuses two planes at one position. Returns empty when every plane lies on the regular grid
// from the first plane to the last, within the tolerance plus twice the positions' rounding
// (each position off by up to its rounding, the grid's ends too); else the step furthest from the
// median step, for the refusal or the warning.
std::string checkSpacing(const std::vector<const DicomSlice*>& s, const std::vector<double>& d,
                         double median, const Vec3& normal, const std::string& what) {
  const double rounding = largestRounding(s, normal);
  for (std::size_t i = 1; i < d.size(); ++i)
    if (DicomSameStack::samePosition(d[i], d[i - 1]))
      throw std::invalid_argument(
          what + ": " + s[i - 1]->name() + " and " + s[i]->name() + " are both at position " +
          text(s[i]->position) + " (duplicate slice" +
          (rounding >= DicomSameStack::kToleranceMm
               ? "; ImagePositionPatient " + roundingText(rounding) + " may be too coarse"
               : std::string()) +
          ")");
  const double step = (d.back() - d.front()) / (d.size() - 1);
  const double allowed = DicomSameStack::kToleranceMm + 2.0 * rounding;
  bool even = true;
  for (std::size_t i = 1; i + 1 < d.size(); ++i)
    even &= std::abs(d[i] - (d.front() + i * step)) <= allowed;
  if (even) return "";
  std::size_t worst = 1;
  for (std::size_t i = 2; i < d.size(); ++i)
    if (std::abs(d[i] - d[i - 1] - median) > std::abs(d[worst] - d[worst - 1] - median)) worst = i;
  std::ostringstream m;
  m << what << ": uneven slice spacing, " << d[worst] - d[worst - 1] << " mm between "
    << s[worst - 1]->name() << " at " << d[worst - 1] << " mm and " << s[worst]->name() << " at "
    << d[worst] << " mm along the normal (elsewhere " << median << " mm): a missing slice or a gap";
  if (rounding > 0) m << " (positions " << roundingText(rounding) << ")";
  return m.str();
}

// The stack must advance along the normal: a sideways drift is a tilted gantry. Returns the
// tilt in degrees (0 when within tolerance, or within what the positions' rounding allows);
// refuses it unless `rectify`.
double checkTilt(const std::vector<const DicomSlice*>& s, const Vec3& normal,
                 const std::string& what, bool rectify) {
  const Vec3 advance = sub(s.back()->position, s.front()->position);
  const double along = dot(advance, normal);
  const Vec3 sideways = sub(advance, scale(normal, along));
  const double drift = norm(sideways);
  const double angle = std::atan2(drift, std::abs(along)) * 180.0 / kPi;
  const double rounding = drift > 0 ? largestRounding(s, scale(sideways, 1.0 / drift)) : 0.0;
  if (angle <= kTiltToleranceDeg || drift <= DicomSameStack::kToleranceMm + 2.0 * rounding)
    return 0.0;
  std::ostringstream m;
  m << what << ": gantry tilt of " << angle << " degrees (slices " << s.front()->name() << " to "
    << s.back()->name() << " advance off their normal)";
  if (!rectify)
    throw std::invalid_argument(m.str() + " (cardio4d import --rectify-tilt resamples it)");
  return angle;
}

DicomStack unplaced(const DicomSlice& s) {
  DicomStack stack;
  stack.slices = {&s};
  stack.geometry.dimensions = {s.columns, s.rows, 1};
  stack.geometry.spacing = {s.columnSpacing, s.rowSpacing,
                            s.sliceThickness > 0 ? s.sliceThickness : 1.0};
  stack.geometry.validate(s.name());
  stack.warning = s.name() +
                  ": no ImagePositionPatient/ImageOrientationPatient; placed at the "
                  "origin with axes along LPS";
  return stack;
}

}  // namespace

DicomStack DicomStackGeometry::build(std::vector<const DicomSlice*> slices, const std::string& what,
                                     bool resampleGaps, bool rectifyTilt) {
  if (slices.empty()) throw std::invalid_argument(what + ": no slice");
  if (slices.size() == 1 && !slices.front()->hasPlane) return unplaced(*slices.front());
  checkPlanes(slices, what);
  const DicomSlice& first = *slices.front();
  Vec3 normal = cross(first.rowDirection, first.columnDirection);
  const double length = norm(normal);
  if (length < 0.5)
    throw std::invalid_argument(first.name() +
                                ": ImageOrientationPatient rows and columns are "
                                "not perpendicular");
  for (double& c : normal) c /= length;
  std::stable_sort(slices.begin(), slices.end(), [&](const DicomSlice* a, const DicomSlice* b) {
    return dot(a->position, normal) < dot(b->position, normal);
  });
  std::vector<double> d;
  for (const DicomSlice* s : slices) d.push_back(dot(s->position, normal));

  DicomStack stack;
  VolumeGeometry& g = stack.geometry;
  g.dimensions = {first.columns, first.rows, static_cast<int>(slices.size())};
  double step = first.sliceThickness > 0 ? first.sliceThickness : 1.0;
  if (slices.size() > 1) {
    step = medianStep(d);
    const std::string uneven = checkSpacing(slices, d, step, normal, what);
    // An even stack's spacing from its ends: rounded positions make single steps uneven.
    if (uneven.empty()) step = (d.back() - d.front()) / (slices.size() - 1);
    stack.tiltDegrees = checkTilt(slices, normal, what, rectifyTilt);
    if (stack.tiltDegrees > 0 && !uneven.empty())
      throw std::invalid_argument(uneven + ", and the gantry is tilted: not resampled");
    if (stack.tiltDegrees > 0) {
      const Vec3 advance = sub(slices.back()->position, slices.front()->position);
      for (int i = 0; i < 3; ++i) stack.stackAxis[i] = advance[i] / (d.back() - d.front());
      std::ostringstream w;
      w << what << ": gantry tilt of " << stack.tiltDegrees
        << " degrees, resampled onto a grid along the slice normal (vtkDICOMCTRectifier)";
      stack.warning = w.str();
    }
    if (!uneven.empty() && !resampleGaps)
      throw std::invalid_argument(
          uneven + " (cardio4d import --resample-gaps resamples it to the median spacing)");
    if (!uneven.empty()) {
      // Planes at the median step from the first to the last position.
      g.dimensions[2] = static_cast<int>(std::lround((d.back() - d.front()) / step)) + 1;
      for (double p : d) stack.sourceOffsets.push_back(p - d.front());
      std::ostringstream w;
      w << uneven << "; resampled to " << g.dimensions[2] << " slices " << step << " mm apart";
      stack.warning = w.str();
    }
  }
  g.spacing = {first.columnSpacing, first.rowSpacing, step};
  g.origin = slices.front()->position;
  for (int r = 0; r < 3; ++r) {
    g.direction[r][0] = first.rowDirection[r];
    g.direction[r][1] = first.columnDirection[r];
    g.direction[r][2] = normal[r];
  }
  g.validate(what);
  stack.slices = std::move(slices);
  return stack;
}

}  // namespace cardio
