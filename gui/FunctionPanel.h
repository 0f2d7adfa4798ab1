#pragma once
// The "function" panel: the chamber (LV or RV), its seed (found automatically by
// ChamberSeedFinder, typed in mm, or picked by a click in an MPR view: the panel is an MprTool),
// the segmentation of every phase (VentricularFunction) and the surfaces (ChamberSurface) built
// on a background thread with progress and cancel, so the heart keeps beating; then the volume
// curve over R-R with the periodic fit and the current time marked, EDV / ESV / SV / EF sampled
// and fitted, the threshold; the chamber's surface in the 3D view (toggle, opacity) and its
// outline on the MPR views (ChamberOutline), both following the cine.
#include <imgui.h>

#include <vtkSmartPointer.h>

#include <atomic>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "MprTool.h"
#include "core/analysis/ChamberOutline.h"
#include "core/analysis/VentricularFunction.h"
#include "render/ChamberSurface.h"

class vtkPolyData;
class vtkRenderer;

namespace cardio {

class FunctionPanel : public MprTool {
 public:
  // Adds the surface's actor to `renderer` (the 3D view's).
  FunctionPanel(const PhaseSeries& series, vtkRenderer* renderer);
  ~FunctionPanel() override;  // cancels and joins a measurement under way; removes the actor
  FunctionPanel(const FunctionPanel&) = delete;
  FunctionPanel& operator=(const FunctionPanel&) = delete;

  void setHome(float left, float top, bool collapsed);
  // Starts measuring `chamber` ("lv" | "rv") from `seed` (nothing: automatic). Every finished
  // measurement is also printed on stdout as one "function: ..." line (for scripts and tests).
  void start(const std::string& chamber, const std::optional<Vec3>& seed);
  bool running() const { return worker_.joinable(); }
  // Per frame, before the 3D render: takes a finished measurement and shows `shownPhase`.
  void update(std::size_t shownPhase);
  // The panel, inside the current ImGui frame; `cardiacFraction` marks the curve.
  void draw(double cardiacFraction);

  // MprTool: while picking, a left click in an MPR view sets the seed there and measures.
  bool active() const override { return picking_; }
  bool mouseDown(MprView& view, ImVec2 screen, int button, int mods) override;
  void mouseMove(MprView&, ImVec2) override {}
  void mouseUp(MprView&, ImVec2, int) override {}
  void draw(const MprView& view, ImDrawList* drawList) const override;

 private:
  struct Outcome {
    std::string chamber;
    bool automatic = false;
    ChamberFunction function;
    std::vector<vtkSmartPointer<vtkPolyData>> surfaces;
    std::string error;  // non-empty: failed (or cancelled)
    double seconds = 0;
  };
  void run(std::string chamber, std::optional<Vec3> seed, BloodPoolOptions options);
  void finish();
  void report(const Outcome& outcome) const;
  void drawSeed();
  void drawProgress();
  void drawResult(double cardiacFraction);
  void drawCurve(double cardiacFraction);

  const PhaseSeries& series_;
  vtkRenderer* renderer_;
  ChamberSurface surface_;
  float home_[2] = {12, 70};
  bool startCollapsed_ = true;
  int chamber_ = 0;   // 0 LV, 1 RV
  int seedMode_ = 0;  // 0 automatic, 1 typed / picked
  float seed_[3] = {0, 0, 0};
  bool papillaryIn_ = true;
  bool picking_ = false;
  bool showSurface_ = true, showOutline_ = true;
  float surfaceOpacity_ = 1.0f;
  std::size_t shownPhase_ = 0;

  // The measurement under way (worker_) and what it hands back.
  std::thread worker_;
  FunctionProgress progress_;
  std::atomic<std::size_t> surfacesBuilt_{0};
  std::mutex mutex_;
  std::optional<Outcome> finished_;

  std::optional<Outcome> result_;
  std::string status_;
  // Outlines per view, recomputed when the view's plane or the phase changes.
  struct CachedOutline {
    std::string key;
    std::vector<OutlineSegment> segments;
  };
  mutable std::map<std::string, CachedOutline> outlines_;
};

}  // namespace cardio
