#pragma once
// `view --state-json FILE`: what the workstation shows when it closes, for tests and scripts:
// the LayoutState, each MPR view's rectangle (window pixels) and plane (world LPS mm), and the
// HU probe's last reading, the cardiac time shown, the slice step, the MPR views' mean time per
// frame and the 3D view's render scale (HWRC's resolution per axis, 1 at full resolution).
#include <string>

namespace cardio {

class Layout;

// Throws std::runtime_error naming the file when it cannot be written.
void writeStateJson(const std::string& path, const Layout& layout, double renderScale);

}  // namespace cardio
