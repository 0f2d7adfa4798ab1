#pragma once
// What the workstation layout gives and takes as plain data (no ImGui types): the layout, the
// maximised view, the linked crosshair and its rotation, the window/level and each MPR view's
// slab and zoom. The workspace file (branch measure) stores it; `view --state-json` dumps it.
#include <array>
#include <string>
#include <vector>

#include "core/VolumeGeometry.h"

namespace cardio {

struct MprViewState {
  std::string name;
  double slabMm = 0;
  std::string mode = "thin";  // thin|mip|minip|mean
  double zoom = 1;
};

struct LayoutState {
  std::string layout = "2x2";  // "2x2" | "1x3" | "single"
  std::string maximised;       // "" or a view name ("axial", ..., "3d")
  Vec3 crosshair{};            // world LPS mm
  std::array<double, 9> rotation{1, 0, 0, 0, 1,
                                 0, 0, 0, 1};  // row-major, applied to the three planes
  double window = 600, level = 200;            // HU
  std::vector<MprViewState> views;
};

}  // namespace cardio
