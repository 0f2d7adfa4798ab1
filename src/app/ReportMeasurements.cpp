#include "ReportMeasurements.h"

#include <algorithm>
#include <cstdio>

#include "core/mpr/Reslicer.h"
#include "core/TextFormat.h"
#include "core/analysis/RoiStatistics.h"

namespace cardio {
namespace {

std::string phaseText(std::size_t phase) { return "phase " + std::to_string(phase); }

// The statistics of an ROI at `phase` (see the header's rule), as one cell.
std::string roiValue(const Measurement& m, const PhaseSeries& series, std::size_t phase,
                     bool shownPhase) {
  const std::string area = formatNumbers("area %.1f mm\xc2\xb2", roiAreaMm2(m));
  if (phase >= series.size())
    return area + "; " + phaseText(phase) + " is not in this study (" +
           std::to_string(series.size()) + " phases): no statistics";
  const Vec3& s = series.geometry().spacing;
  const ReslicePlane plane = roiPlane(m, std::min({s[0], s[1], s[2]}));
  const RoiStatistics r =
      roiStatistics(m, plane, Reslicer().reslice(series.phase(phase).volume, plane));
  if (r.pixels == 0) return area + "; outside the volume: no statistics";
  return formatNumbers("mean %.1f \xc2\xb1 %.1f HU, ", r.meanHu, r.sdHu) +
         formatNumbers("min %.1f HU, max %.1f HU, ", r.minHu, r.maxHu) + area + " (" +
         std::to_string(r.pixels) + " pixels at " + phaseText(phase) +
         (shownPhase ? ", the phase shown)" : ")");
}

std::string value(const Measurement& m, const PhaseSeries& series, std::size_t shown) {
  switch (m.kind) {
    case MeasurementKind::Distance:
      return formatNumbers("%.1f mm", distanceMm(m));
    case MeasurementKind::Angle:
      return formatNumbers("%.1f\xc2\xb0", angleDegrees(m));
    case MeasurementKind::Point:
      return formatNumbers("(%.1f, %.1f, %.1f) mm", m.points[0][0], m.points[0][1], m.points[0][2]);
    case MeasurementKind::Ellipse:
    case MeasurementKind::Polygon:
      return roiValue(m, series, m.phase.value_or(shown), !m.phase);
  }
  return "";
}

}  // namespace

void addMeasurements(const Workspace& workspace, const PhaseSeries& series,
                     const std::string& source, StudyReport& report) {
  report.measurementNote = source;
  if (workspace.measurements.empty()) {
    report.measurementNote += ": no measurements";
    return;
  }
  report.measurementHeader = {"#", "kind", "value", "phase", "view", "text"};
  for (const Measurement& m : workspace.measurements)
    report.measurementRows.push_back(
        {std::to_string(m.id), measurementKindName(m.kind), value(m, series, workspace.phase),
         m.phase ? phaseText(*m.phase) : "all phases", m.view.empty() ? "-" : m.view, m.text});
}

}  // namespace cardio
