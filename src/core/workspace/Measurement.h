#pragma once
// A measurement on the MPR views, in world (LPS) millimetres so that it stays where it is in the
// patient whatever plane, zoom or phase is shown:
//   Distance  2 points
//   Angle     3 points, the vertex in the middle
//   Ellipse   3 points: the centre, the end of the first semi-axis, the end of the second
//             (the two semi-axes perpendicular, so the three points span the ellipse's plane)
//   Polygon   3 or more vertices in one plane (a closed outline, edges in vertex order)
//   Point     1 point with its text
// A measurement belongs to one phase (the phase shown when it was made) or to all phases.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "core/VolumeGeometry.h"

namespace cardio {

enum class MeasurementKind { Distance, Angle, Ellipse, Polygon, Point };

struct Measurement {
  int id = 0;
  MeasurementKind kind = MeasurementKind::Distance;
  std::vector<Vec3> points;
  std::string text;                  // the annotation of a Point; a free label for the others
  std::optional<std::size_t> phase;  // nullopt: all phases
  std::string view;                  // the view it was made in ("axial", ...); may be empty

  bool operator==(const Measurement& other) const;
  bool operator!=(const Measurement& other) const { return !(*this == other); }
};

// Polygon vertices and ellipse axes may leave their plane by this much (mm): far below any CT
// voxel, far above the rounding of points taken from one view plane.
constexpr double kCoplanarToleranceMm = 1e-3;
// |cos| of the angle between an ellipse's semi-axes may be this much (perpendicular axes).
constexpr double kPerpendicularTolerance = 1e-6;

// "distance", "angle", "ellipse", "polygon", "point".
std::string measurementKindName(MeasurementKind kind);
// Throws std::invalid_argument naming the text and the known names.
MeasurementKind parseMeasurementKind(const std::string& name);
bool isRoi(MeasurementKind kind);  // Ellipse or Polygon

// Throws std::invalid_argument saying what is wrong: the wrong number of points, a coordinate
// that is not finite, coincident points (a zero distance, an angle arm or a semi-axis of zero
// length), ellipse axes not perpendicular, polygon vertices not in one plane or enclosing no area.
void validateMeasurement(const Measurement& m);

// Both throw std::invalid_argument for another kind.
double distanceMm(const Measurement& m);    // |p1 - p0|
double angleDegrees(const Measurement& m);  // between p0 - p1 and p2 - p1, in [0, 180]
// The ROI's own area in mm², in closed form: pi a b for the ellipse, the shoelace formula in
// the polygon's plane (for a simple polygon). Throws std::invalid_argument for a non-ROI.
double roiAreaMm2(const Measurement& m);
// Unit normal of an ROI's plane (ellipse: a x b; polygon: Newell's method), for a non-ROI throws.
Vec3 roiNormal(const Measurement& m);

bool visibleAtPhase(const Measurement& m, std::size_t phase);
// Largest distance (mm) of its points from the plane through `point` with unit normal `normal`:
// a measurement is drawn on a view whose plane it lies in within half a slice.
double distanceFromPlane(const Measurement& m, const Vec3& point, const Vec3& normal);

}  // namespace cardio
