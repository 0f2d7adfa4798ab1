#pragma once
// The measurements section of `cardio4d report` (io/export/StudyReport): a workspace's measurements
// with their values, and the ROI statistics computed from the study.
//
// The ROI statistics are core/analysis/RoiStatistics's roiHuStatistics, the numbers and text the
// viewer's measurement panel shows: a thin plane through the ROI on the voxel grid (trilinear;
// an ROI on a voxel plane counts the voxels whose centres lie inside it), in the volume of the
// measurement's own phase, and for an all-phases ROI of the phase the workspace was showing
// (Workspace::phase). A phase the study does not have gets the reason instead of numbers.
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
