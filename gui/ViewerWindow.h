#pragma once
// The workstation window: GLFW owns the window and its OpenGL context, VTK draws the scene
// into it through vtkGenericOpenGLRenderWindow, the ImGui panel is drawn on top, and the
// phantom beats on a CineClock. Mouse and keys go to ImGui first, then to the camera; 'm'
// cycles the scene's renderer (hwrc -> vtk-gpu -> softrc), 'i' switches temporal
// interpolation (the continuous cardiac time instead of the phase index). The window holds the
// workstation Layout: the three linked MPR views and the 3D view (docs/WORKSTATION.md), which
// gets the mouse before the camera (the camera only in the 3D view); 'r' resets the oblique
// planes, PageUp/PageDown scroll the MPR view under the cursor.
#include <vtkSmartPointer.h>

#include <memory>
#include <stdexcept>
#include <string>

#include "CameraControl.h"
#include "EcgPanel.h"
#include "FunctionPanel.h"
#include "Layout.h"
#include "MprPanel.h"
#include "ExportPanel.h"
#include "StereoDisplay.h"
#include "TransferFunctionEditor.h"
#include "ViewerPanel.h"
#include "VoiBoxWidget.h"
#include "core/CineClock.h"
#include "core/raycast/RenderScaleControl.h"

struct GLFWwindow;
class vtkGenericOpenGLRenderWindow;

namespace cardio {

class CardiacScene;
class GatedDisplay;
class InputScript;
class LiveGating;
class PlaneOutlines;
class ScriptPlayer;
class StudyWorkspace;

struct ViewerWindowOptions {
  int width = 1200;
  int height = 900;
  std::string title = "cardio4d";
  // The stereo output it opens with (the panel changes it); quad-buffer asks for a GLFW_STEREO
  // visual (shutter glasses) and shows mono, saying so, where the display has none.
  StereoMode stereo = StereoMode::Off;
  int exitAfterFrames = 0;      // > 0: close after that many frames (tests drive the window)
  double exitAfterSeconds = 0;  // > 0: close after that long
  std::string screenshot;       // non-empty: the last frame (panels included) to this PNG
  // The ECG gating (view --ecg): the heart follows it instead of the free cine clock. Each
  // change between gated and free-running is printed on stdout ("gating: ..."), and a summary
  // line when the window closes.
  LiveGating* gating = nullptr;
  std::string layout = "2x2";           // "2x2" | "1x3" | "single" (Layout)
  const InputScript* script = nullptr;  // replayed (ScriptPlayer); the window closes at its end
  std::string screenshotAtEnd;          // non-empty: the last frame to this PNG
  std::string stateJson;                // non-empty: the state at exit to this JSON (StateJson.h)
  // The measurements and workspace (StudyWorkspace.h): the study's name (the input's absolute
  // path or the phantom spec) and its workspace file ("": none, nothing restored or saved).
  std::string study;
  std::string workspace;
  // Cardiac function (view --function lv|rv): the function panel measures that chamber from an
  // automatic seed as the window opens, and prints the result on stdout ("function: ...");
  // exitAfterSeconds waits for it.
  std::string function;
  // The 3D view's render scale while the free-running cine plays or the camera moves: 0 picks
  // it each frame to hold the phase interval (core/raycast/RenderScaleControl), else fixed (0, 1].
  double renderScale = 0;
};

// No window could be opened (no display, no OpenGL 3.2 core context): callers fall back to
// rendering offscreen.
struct NoWindowError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class ViewerWindow {
 public:
  // Opens the window; throws NoWindowError naming why it could not. When quad-buffer stereo
  // is asked for but the display has no stereo visual, opens a mono window and says so on
  // stderr (the panel still offers anaglyph, side-by-side and interlaced).
  ViewerWindow(CardiacScene& scene, const ViewerWindowOptions& options);
  ~ViewerWindow();
  ViewerWindow(const ViewerWindow&) = delete;
  ViewerWindow& operator=(const ViewerWindow&) = delete;

  bool quadBufferStereo() const { return stereo_; }
  // The main loop until the window closes (Esc, q, the close button) or exitAfterFrames;
  // returns the exit status. With exitAfterFrames its last frame is checked on stdout:
  // "view: the last frame drew K of the M pixels in the heart's footprint".
  int run();
  // The views (the measurement tools hook in here: Layout::addTool).
  Layout& layout() { return layout_; }

 private:
  static ViewerWindow& of(GLFWwindow* window);
  static void onKey(GLFWwindow* window, int key, int scancode, int action, int mods);
  static void onMouseButton(GLFWwindow* window, int button, int action, int mods);
  static void onCursor(GLFWwindow* window, double x, double y);
  static void onScroll(GLFWwindow* window, double dx, double dy);

  void openWindow(const ViewerWindowOptions& options);
  void bridgeVtk();
  void initImGui();
  // The panels' first positions for the layout.
  void placePanels(const ViewerWindowOptions& options);
  // `last`: report how much of the heart's screen footprint the volume covered.
  void drawFrame(CineClock::Clock::time_point now, bool last);
  // The gated frame: the scene at the cardiac time the gating gives for the frame's present
  // instant, with the step the step control picks, timed for the latency estimate. The cine
  // clock is set to match, so that the main panel shows the gated phase; paused, the cine clock
  // rules.
  void drawGatedFrame(bool last);
  // The layout arranged for the window's size, the MPR views resliced where needed and the 3D
  // view rendered into its viewport (nothing when no 3D view is shown); returns the 3D view's
  // time to glFinish, s.
  double renderViews();
  void drawOverlay(CineClock::Clock::time_point now, double nowS);
  // The free-running frame took `renderS` in the 3D view and `otherS` besides: the next frame's
  // render scale (full resolution when paused and the camera still, or on another mapper).
  void controlRenderScale(double renderS, double otherS);
  // The closing line of where the frames' time went and the render scale they averaged.
  void reportFrameTimes(int frames) const;
  // The script's, the last frame's (`last`) and --screenshot-at-end's screenshots of this frame.
  void saveScreenshots(bool last);
  void reportGating(bool last);
  // The window's back buffer as drawn (scene and panels) to a PNG; std::runtime_error naming
  // the file when it cannot be written.
  void saveScreenshot(const std::string& path);
  // Pixels of the heart box's screen rectangle that differ from the background, read back
  // before the panel is drawn over them, on stdout (lets tests see that the window drew the heart).
  void reportHeartFootprint();
  // Says on stderr why HWRC gave way to SOFTRC (the panel says it too); nothing for "".
  static void reportFallback(const std::string& message);

  CardiacScene& scene_;
  int exitAfterFrames_;
  double exitAfterSeconds_;
  std::string screenshot_;
  LiveGating* gating_;
  std::unique_ptr<GatedDisplay> gatedDisplay_;
  EcgPanel ecgPanel_;
  int reportedGated_ = -1;  // the gated state last printed (-1: none yet)
  bool stereo_ = false;
  GLFWwindow* window_ = nullptr;
  vtkSmartPointer<vtkGenericOpenGLRenderWindow> renderWindow_;
  CineClock clock_;
  CameraControl camera_;
  ViewerPanel panel_;
  ExportPanel exportPanel_;  // screenshots and movies (its frames ride on the main loop)
  VoiBoxWidget voiBox_;      // the VOI over the 3D view; takes left presses on its handles
  std::unique_ptr<StereoDisplay> stereoDisplay_;
  double smoothedFrameSeconds_ = 0.0;
  double fixedRenderScale_ = 0;  // ViewerWindowOptions::renderScale
  RenderScaleControl renderScaleControl_;
  // Sums over the free-running frames, s: the MPR views, the 3D view (to glFinish), the panels,
  // the swap, and the render scale each frame used.
  struct FrameTimes {
    double mprS = 0, renderS = 0, overlayS = 0, swapS = 0, scale = 0;
    int frames = 0;
  } frameTimes_;
  double cursorX_ = 0.0, cursorY_ = 0.0;  // last position GLFW reported
  Layout layout_;
  MprPanel mprPanel_;
  std::unique_ptr<PlaneOutlines> outlines_;
  std::unique_ptr<ScriptPlayer> script_;
  std::string scriptScreenshot_;  // asked for by the script this frame
  std::string screenshotAtEnd_, stateJson_;
  CineClock::Clock::time_point firstDrawn_{};  // when the first frame was drawn
  std::unique_ptr<StudyWorkspace> study_;      // measurements and the workspace file
  // Cardiac function and the transfer-function editor (docs/FUNCTION.md, docs/TF-EDITOR.md).
  std::unique_ptr<FunctionPanel> functionPanel_;
  std::unique_ptr<TransferFunctionEditor> tfEditor_;
};

}  // namespace cardio
