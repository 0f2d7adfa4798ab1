#pragma once
// `cardio4d view` without a window: a few phases of the beat rendered offscreen to PNG files.
// Debian's VTK is GLX-only, so offscreen still needs an X server (Xvfb does).
#include <string>
#include <vector>

namespace cardio {

class CardiacScene;

struct HeadlessViewOptions {
  std::string outDir = "cardio4d-view";
  int frames = 0;  // phases to render, evenly over R-R; 0: every phase
  int width = 512;
  int height = 512;
};

// True when an X display is named (DISPLAY set); offscreen VTK cannot run otherwise.
bool haveXDisplay();

// The phases `frames` evenly spaced phases of `phaseCount` land on, in order, distinct.
std::vector<std::size_t> headlessPhases(std::size_t phaseCount, int frames);

// Renders those phases of the scene with its mapper to outDir/phase_KK.png (KK: the phase
// index) and returns the paths written; where HWRC cannot run it falls back to SOFTRC, saying
// so on stderr. Throws std::runtime_error naming the folder or file that cannot be
// written.
std::vector<std::string> renderHeadless(CardiacScene& scene, const HeadlessViewOptions& options);

}  // namespace cardio
