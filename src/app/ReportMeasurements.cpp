#include "ReportMeasurements.h"

#include <algorithm>

#include "core/TextFormat.h"
#include "core/analysis/RoiStatistics.h"

namespace cardio {
namespace {

std::string phaseText(std::size_t phase) { return "phase " + std::to_string(phase); }

// The statistics of an ROI at `phase` (core/analysis/RoiStatistics: the panel's numbers), as one
// cell.
std::string roiValue(const Measurement& m, const PhaseSeries& series, std::size_t phase) {
  if (phase >= series.size())
    return formatNumbers("area %.1f mm\xc2\xb2", roiAreaMm2(m)) + "; " + phaseText(phase) +
           " is not in this study (" + std::to_string(series.size()) + " phases): no statistics";
  return roiStatisticsText(m, roiHuStatistics(m, series.phase(phase).volume), phase);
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
      return roiValue(m, series, roiPhase(m, shown));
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
  if (std::any_of(workspace.measurements.begin(), workspace.measurements.end(),
                  [](const Measurement& m) { return isRoi(m.kind); }))
    report.measurementNote +=
        " (ROI statistics as the viewer's measurement panel lists them: a thin plane on the "
        "voxel grid, trilinear, in the ROI's own phase, or for an all-phases ROI the phase "
        "shown)";
  report.measurementHeader = {"#", "kind", "value", "phase", "view", "text"};
  for (const Measurement& m : workspace.measurements)
    report.measurementRows.push_back(
        {std::to_string(m.id), measurementKindName(m.kind), value(m, series, workspace.phase),
         m.phase ? phaseText(*m.phase) : "all phases", m.view.empty() ? "-" : m.view, m.text});
}

}  // namespace cardio
