#include "StateJson.h"

#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "Layout.h"

namespace cardio {

namespace {

nlohmann::ordered_json planeJson(const ReslicePlane& p) {
  return {{"centre", p.centre()}, {"right", p.right()},      {"up", p.up()},
          {"normal", p.normal()}, {"spacing", p.spacingX()}, {"width", p.width()},
          {"height", p.height()}};
}

}  // namespace

void writeStateJson(const std::string& path, const Layout& layout, double renderScale) {
  const LayoutState s = layout.state();
  nlohmann::ordered_json j;
  j["layout"] = s.layout;
  j["maximised"] = s.maximised;
  j["crosshair"] = s.crosshair;
  j["rotation"] = s.rotation;
  j["window"] = s.window;
  j["level"] = s.level;
  j["cardiac_time"] = layout.cineTime().fraction;  // of R-R, the 3D view's
  j["temporal_interpolation"] = layout.cineTime().interpolate;
  j["slice_step_mm"] = layout.sliceStepMm();
  j["mpr_ms_per_frame"] = layout.mprMsPerFrame();
  j["render_scale"] = renderScale;
  j["views"] = nlohmann::ordered_json::array();
  for (const MprViewState& vs : s.views) {
    const MprView& v = *layout.view(vs.name);
    j["views"].push_back({{"name", vs.name},
                          {"slab_mm", vs.slabMm},
                          {"mode", vs.mode},
                          {"zoom", vs.zoom},
                          {"rect", {v.rectMin().x, v.rectMin().y, v.rectMax().x, v.rectMax().y}},
                          {"plane", planeJson(v.plane())},
                          {"phase", v.shownPhase()},
                          {"reslice_ms", v.lastResliceMs()}});
  }
  const ProbeReading& p = layout.probe();
  j["probe"] = {{"valid", p.valid}, {"view", p.view},   {"hu", p.hu},      {"inside", p.inside},
                {"world", p.world}, {"voxel", p.voxel}, {"phase", p.phase}};
  std::ofstream out(path);
  out << j.dump(2) << "\n";
  if (!out) throw std::runtime_error("cannot write the state file " + path);
}

}  // namespace cardio
