#pragma once
// The viewer's stereo output (paper 3.5, docs/STEREO.md): both eyes of the stereo rig
// (render/StereoCamera) built from the interactive mono camera every frame, so they follow
// rotation, zoom and the beating heart. Quad-buffer (shutter glasses) lets VTK draw the eyes into
// the back-left and back-right buffers of a GLFW_STEREO visual, an observer on the renderer's
// StartEvent putting each eye's matrices on the camera; anaglyph, side-by-side (each eye squeezed
// into half the window, for 3D monitors) and row-interlaced (passive polarised monitors) render
// the two eyes one after the other, read them back and show StereoComposer's image. The mono
// camera stays the renderer's between frames, so the mouse keeps driving it.
#include <vtkSmartPointer.h>

#include <string>
#include <vector>

#include "core/raycast/RgbaImage.h"
#include "render/StereoCamera.h"

class vtkCallbackCommand;
class vtkCamera;
class vtkGenericOpenGLRenderWindow;
class vtkObject;
class vtkRenderer;

namespace cardio {

enum class StereoMode { Off, QuadBuffer, Anaglyph, SideBySide, Interlaced };

// "off", "quad", "anaglyph", "side-by-side", "interlaced"; throws std::invalid_argument naming
// the text and the known names.
StereoMode parseStereoMode(const std::string& name);
std::string stereoModeName(StereoMode mode);
std::vector<StereoMode> stereoModes();

class StereoDisplay {
 public:
  // `quadBufferVisual`: the window has a stereo visual (GLFW_STEREO was granted).
  StereoDisplay(vtkGenericOpenGLRenderWindow* window, vtkRenderer* renderer, bool quadBufferVisual);
  ~StereoDisplay();
  StereoDisplay(const StereoDisplay&) = delete;
  StereoDisplay& operator=(const StereoDisplay&) = delete;

  // Quad-buffer without a stereo visual is refused (std::invalid_argument saying so).
  void setMode(StereoMode mode);
  StereoMode mode() const { return mode_; }
  bool quadBufferAvailable() const { return quadBufferVisual_; }
  StereoSettings& settings() { return settings_; }
  // The rig of the last stereo frame (its zero-parallax distance is shown in the panel).
  double zeroParallaxDistance() const { return zeroParallax_; }

  // Draws one frame of the scene into the window in the current mode (not swapped).
  void render();

 private:
  static void onRenderStart(vtkObject*, unsigned long, void* self, void*);
  StereoRig currentRig(vtkCamera* mono, int width, int height);
  RgbaImage renderEye(vtkCamera* mono, const StereoRig& rig, StereoEye eye, int width, int height);
  void renderQuadBuffer(vtkCamera* mono, int width, int height);
  void renderComposed(vtkCamera* mono, int width, int height);

  vtkGenericOpenGLRenderWindow* window_;
  vtkRenderer* renderer_;
  bool quadBufferVisual_;
  StereoMode mode_ = StereoMode::Off;
  StereoSettings settings_;
  double zeroParallax_ = 0.0;
  vtkSmartPointer<vtkCamera> eye_;  // the camera the renderer draws an eye with
  vtkSmartPointer<vtkCallbackCommand> eyeHook_;
  vtkCamera* quadMono_ = nullptr;  // during a quad-buffer frame: the mono camera
  const StereoRig* quadRig_ = nullptr;
};

}  // namespace cardio
