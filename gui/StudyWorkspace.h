#pragma once
// The study's measurements and workspace in the window (docs/MEASUREMENTS.md): the
// MeasurementSet with its tool on the MPR views and its panel, and the workspace file: restored
// when the window opens (a broken file is reported and left as it is; the window starts from
// defaults and WorkspaceFile::save copies the broken file aside before its first save) if it
// is this study's: its identity (core/workspace/StudyIdentity, computed from the series as the
// window opens) must match. One of another study, or without an identity, is not restored: the
// reason is printed, the file moved aside unchanged (WorkspaceFile::moveAside) and a fresh
// workspace started; nothing is merged. Then the workspace is
// captured every frame and saved by WorkspaceAutosave whenever it changed (at most every 0.5 s,
// and when the window closes), so nothing that was on screen a second ago is lost.
// The cine's phase and cardiac time are saved while it is paused; while it plays they change
// every frame and the last paused (or restored) ones are kept.
#include <filesystem>
#include <memory>
#include <string>

#include "MeasurementPanel.h"
#include "MeasurementTool.h"
#include "core/CineClock.h"
#include "core/workspace/MeasurementSet.h"
#include "core/workspace/StudyIdentity.h"
#include "core/workspace/Workspace.h"

namespace cardio {

class CardiacScene;
class Layout;
class WorkspaceAutosave;

class StudyWorkspace {
 public:
  // `file` empty: no workspace file (nothing restored or saved). Adds the tool to the layout.
  StudyWorkspace(CardiacScene& scene, Layout& layout, std::string study,
                 std::filesystem::path file);
  ~StudyWorkspace();

  // What the file holds into the layout, scene, measurements and `clock`; says on stdout what
  // it restored, on stderr why it could not.
  void restore(CineClock& clock, CineClock::Clock::time_point now);
  // Per frame, after the views are resliced: the ROI statistics and the autosave.
  void frame(const CineClock& clock, CineClock::Clock::time_point now);
  void drawPanel() { panel_.draw(); }
  bool key(int key, int mods) { return panel_.key(key, mods); }
  void setHome(float left, float top, bool collapsed) { panel_.setHome(left, top, collapsed); }
  // The last state saved (waits for the disk) and the measurements listed on stdout.
  void close(const CineClock& clock, CineClock::Clock::time_point now);

  MeasurementSet& measurements() { return set_; }

 private:
  Workspace capture(const CineClock& clock, CineClock::Clock::time_point now);
  // True when `ws` is this study's; otherwise says why, moves the file aside (or, when it cannot,
  // stops saving so that it is never overwritten).
  bool belongsHere(const Workspace& ws);
  void applyScene(const Workspace& ws);
  void applyCine(const Workspace& ws, CineClock& clock, CineClock::Clock::time_point now);

  CardiacScene& scene_;
  Layout& layout_;
  std::string study_;
  StudyIdentity identity_;
  std::filesystem::path file_;
  MeasurementSet set_;
  MeasurementTool tool_;
  MeasurementPanel panel_;
  std::unique_ptr<WorkspaceAutosave> autosave_;
  std::size_t pausedPhase_ = 0;
  double pausedTime_ = 0;
};

}  // namespace cardio
