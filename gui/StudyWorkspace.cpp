#include "StudyWorkspace.h"

#include <vtkCamera.h>
#include <vtkRenderer.h>
#include <vtkVolume.h>

#include <algorithm>
#include <iostream>

#include "Layout.h"
#include "io/export/WorkspaceAutosave.h"
#include "io/export/WorkspaceFile.h"
#include "render/CardiacScene.h"

namespace cardio {
namespace {

LayoutState toLayout(const Workspace& ws) {
  LayoutState s;
  s.layout = ws.layout;
  s.maximised = ws.maximised;
  s.crosshair = ws.crosshair;
  s.rotation = ws.rotation;
  s.window = ws.window;
  s.level = ws.level;
  for (const WorkspaceViewState& v : ws.views)
    s.views.push_back({v.name, v.slabMm, v.mode, v.zoom});
  return s;
}

void fromLayout(const LayoutState& s, Workspace& ws) {
  ws.layout = s.layout;
  ws.maximised = s.maximised;
  ws.crosshair = s.crosshair;
  ws.rotation = s.rotation;
  ws.window = s.window;
  ws.level = s.level;
  ws.views.clear();
  for (const MprViewState& v : s.views) ws.views.push_back({v.name, v.slabMm, v.mode, v.zoom});
}

Vec3 vec3(const double* v) { return {v[0], v[1], v[2]}; }

}  // namespace

StudyWorkspace::StudyWorkspace(CardiacScene& scene, Layout& layout, std::string study,
                               std::filesystem::path file)
    : scene_(scene),
      layout_(layout),
      study_(std::move(study)),
      file_(std::move(file)),
      tool_(set_, [this](const Measurement& m) { return panel_.label(m); }),
      panel_(set_, tool_) {
  layout_.addTool(&tool_);
  tool_.setSliceMm(layout_.sliceStepMm());
}

StudyWorkspace::~StudyWorkspace() = default;

void StudyWorkspace::restore(CineClock& clock, CineClock::Clock::time_point now) {
  if (file_.empty()) return;
  identity_ = StudyIdentity::of(scene_.series());
  autosave_ = std::make_unique<WorkspaceAutosave>(file_);
  if (!std::filesystem::exists(file_)) {
    std::cout << "workspace: " << file_.string() << " (new)\n";
    return;
  }
  Workspace ws;
  try {
    ws = WorkspaceFile::load(file_);
  } catch (const WorkspaceError& e) {
    std::cerr << "view: " << e.what()
              << "\nview: starting from defaults; the file is left as it is and copied aside "
                 "(NAME.broken-TIME) before the first save\n";
    return;
  }
  if (!belongsHere(ws)) return;
  try {
    layout_.apply(toLayout(ws));
  } catch (const std::invalid_argument& e) {
    std::cerr << "view: workspace " << file_.string() << ": layout not restored: " << e.what()
              << "\n";
  }
  applyScene(ws);
  set_.assign(ws.measurements, ws.nextMeasurementId);
  applyCine(ws, clock, now);
  autosave_->markSaved(ws);
  std::cout << "workspace: restored " << file_.string() << " (" << ws.measurements.size()
            << " measurements)\n";
}

bool StudyWorkspace::belongsHere(const Workspace& ws) {
  const std::string why = ws.mismatch(identity_);
  if (why.empty()) return true;
  std::cerr << "view: workspace " << file_.string() << " not restored: " << why << "\n";
  try {
    const auto aside = WorkspaceFile::moveAside(file_, ws.identity ? "other-study" : "unverified");
    std::cerr << "view: it is kept aside, unchanged, as " << aside.string()
              << "; starting a fresh workspace\n";
  } catch (const WorkspaceError& e) {
    // It stays where it is, and this session saves nothing over it.
    std::cerr << "view: " << e.what() << "\nview: this session's workspace is not saved\n";
    autosave_.reset();
  }
  return false;
}

void StudyWorkspace::applyScene(const Workspace& ws) {
  if (ws.transferFunction) scene_.setTransferFunction(*ws.transferFunction);
  if (!ws.camera) return;
  vtkCamera* camera = scene_.renderer()->GetActiveCamera();
  camera->SetPosition(ws.camera->position.data());
  camera->SetFocalPoint(ws.camera->focalPoint.data());
  camera->SetViewUp(ws.camera->viewUp.data());
  camera->SetViewAngle(ws.camera->viewAngle);
  // The volume's own bounds: before the first frame the renderer knows no visible props yet.
  double bounds[6];
  scene_.volume()->GetBounds(bounds);
  scene_.renderer()->ResetCameraClippingRange(bounds);
}

void StudyWorkspace::applyCine(const Workspace& ws, CineClock& clock,
                               CineClock::Clock::time_point now) {
  pausedPhase_ = std::min(ws.phase, clock.phaseCount() - 1);
  pausedTime_ = ws.cardiacTime;
  std::vector<double> percent;
  for (std::size_t k = 0; k < clock.phaseCount(); ++k) percent.push_back(clock.phasePercent(k));
  // Cardiac time 0 that long ago: the clock reads the saved time now.
  const auto since = std::chrono::duration_cast<CineClock::Clock::duration>(
      std::chrono::duration<double, std::milli>(ws.cardiacTime * clock.rrIntervalMs()));
  clock = CineClock(percent, clock.heartRateBpm(), now - since);
  if (!ws.playing) clock.pause(now);
}

Workspace StudyWorkspace::capture(const CineClock& clock, CineClock::Clock::time_point now) {
  Workspace ws;
  ws.study = study_;
  ws.identity = identity_;
  fromLayout(layout_.state(), ws);
  ws.transferFunction = scene_.transferFunction();
  vtkCamera* camera = scene_.renderer()->GetActiveCamera();
  ws.camera = WorkspaceCamera{vec3(camera->GetPosition()), vec3(camera->GetFocalPoint()),
                              vec3(camera->GetViewUp()), camera->GetViewAngle()};
  ws.playing = !clock.paused();
  if (clock.paused()) {
    // The phase the views show (the nearest one while they interpolate in time): the one an
    // all-phases ROI's statistics are taken at, here and in `report`.
    pausedPhase_ = scene_.shownPhase();
    pausedTime_ = clock.cardiacFraction(now);
  }
  ws.phase = pausedPhase_;
  ws.cardiacTime = pausedTime_;
  ws.measurements = set_.all();
  ws.nextMeasurementId = set_.nextId();
  return ws;
}

void StudyWorkspace::frame(const CineClock& clock, CineClock::Clock::time_point now) {
  tool_.setSliceMm(layout_.sliceStepMm());
  panel_.update(layout_, scene_.series());
  if (autosave_) autosave_->offer(capture(clock, now));
}

void StudyWorkspace::close(const CineClock& clock, CineClock::Clock::time_point now) {
  if (autosave_) {
    autosave_->offer(capture(clock, now));
    autosave_->flush();
    if (autosave_->lastError().empty() && autosave_->saves() > 0)
      std::cout << "workspace: saved " << file_.string() << "\n";
  }
  panel_.printSummary(std::cout);
}

}  // namespace cardio
