#pragma once
// The measurements section of `cardio4d report` (io/export/StudyReport): a workspace's measurements
// with their values, and the ROI statistics computed from the study.
//
// The phase rule: an ROI's statistics are taken from the study at the measurement's own phase,
// and for an all-phases ROI at the phase the workspace was showing (Workspace::phase), as the
// viewer's measurement panel lists them then. They are computed as that panel does when no view
// shows the ROI's plane: core/analysis/RoiStatistics over roiPlane(roi, the smallest voxel
// spacing), resliced (trilinear, thin) through that phase's volume. A phase the study does not have
// gets the reason instead of numbers.
#include <string>

#include "core/PhaseSeries.h"
#include "core/workspace/Workspace.h"
#include "io/export/StudyReport.h"

namespace cardio {

// Fills report.measurementHeader and measurementRows, one row per measurement in creation
// order; `source` (which workspace, and why) becomes report.measurementNote.
void addMeasurements(const Workspace& workspace, const PhaseSeries& series,
                     const std::string& source, StudyReport& report);

}  // namespace cardio
