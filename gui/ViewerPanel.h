#pragma once
// The workstation's Dear ImGui panel: phase (k / N, R-R %), cardiac time, smoothed frame rate,
// an editable heart rate that sets the cine rate, play/pause, step, a phase slider, the
// temporal-interpolation switch, the transfer-function preset and the renderer (hwrc, vtk-gpu
// or softrc) with HWRC's phase residency, dynamic multiresolution (paper 3.4): the VOI box
// (size as a fraction of the volume, centre), n and the context adjustment, and the stereo
// output.
#include <string>
#include <vector>

#include "core/CineClock.h"

namespace cardio {

class CardiacScene;
class StereoDisplay;

class ViewerPanel {
 public:
  ViewerPanel();

  // Draws the panel inside the current ImGui frame and applies what the user changed to the
  // clock and the scene.
  void draw(CineClock& clock, CardiacScene& scene, StereoDisplay& stereo, double framesPerSecond,
            CineClock::Clock::time_point now);
  // Where the panel first opens (window pixels), and whether collapsed (the workstation's
  // multi-view layouts open it collapsed in the 3D view's corner).
  void setHome(float x, float y, bool collapsed) {
    home_[0] = x, home_[1] = y, startCollapsed_ = collapsed;
  }

 private:
  // The renderer combo (hwrc, vtk-gpu, softrc), why HWRC is not available, SOFTRC's notes.
  void drawRenderer(CardiacScene& scene);
  // The phase slider (pauses on the chosen phase) and the temporal-interpolation checkbox.
  void drawPhaseControls(CineClock& clock, CardiacScene& scene, CineClock::Clock::time_point now);

  // The multiresolution controls; applies every change to the scene at once (uniforms).
  void drawMultiresolution(CardiacScene& scene);

  // The stereo mode (quad-buffer greyed out without a stereo visual), preset, eye separation and
  // focal distance (docs/STEREO.md).
  void drawStereo(StereoDisplay& stereo);

  float home_[2] = {12.0f, 12.0f};
  bool startCollapsed_ = false;
  std::vector<std::string> presetNames_;
  int preset_ = 0;
  bool multires_ = false;
  float voiFraction_ = 0.3f;
  float voiCentre_[3] = {0.0f, 0.0f, 0.0f};  // offset from the volume's centre, per extent
  int multiresN_ = 3;
  int adjust_ = 0;  // exact, lambda, none
  float lambda_ = 1.9f;
};

}  // namespace cardio
