#pragma once
// What `cardio4d function` and `cardio4d report` share of the ventricular function: the
// automatic seed (ChamberSeedFinder) with its refusal, and the volume curve plot.
#include <string>

#include "core/PhaseSeries.h"
#include "core/analysis/VentricularFunction.h"
#include "core/VolumeGeometry.h"

namespace cardio {

// The seed of `chamber` ("lv" or "rv") found in phase 0; throws std::invalid_argument naming
// `input` when there is no such chamber.
Vec3 findChamberSeed(const PhaseSeries& series, const std::string& chamber,
                     const std::string& input);

// The volume curve over R-R with ED and ES marked (and the periodic fit) as a PNG; `label` is
// the chamber's name on the title ("LV", "RV"). Needs an X display (VTK charts).
void writeFunctionPlot(const ChamberFunction& f, const std::string& label, const std::string& path);

}  // namespace cardio
