#include "StereoDisplay.h"

#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkFloatArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <stdexcept>

#include "core/raycast/StereoComposer.h"
#include "render/FloatTarget.h"

namespace cardio {

namespace {

const std::vector<std::pair<std::string, StereoMode>>& modeTable() {
  static const std::vector<std::pair<std::string, StereoMode>> t = {
      {"off", StereoMode::Off},
      {"quad", StereoMode::QuadBuffer},
      {"anaglyph", StereoMode::Anaglyph},
      {"side-by-side", StereoMode::SideBySide},
      {"interlaced", StereoMode::Interlaced}};
  return t;
}

StereoOutput composedOutput(StereoMode mode) {
  switch (mode) {
    case StereoMode::Anaglyph:
      return StereoOutput::Anaglyph;
    case StereoMode::SideBySide:
      return StereoOutput::SideBySideHalf;
    default:
      return StereoOutput::Interlaced;
  }
}

}  // namespace

StereoMode parseStereoMode(const std::string& name) {
  std::string known;
  for (const auto& [n, mode] : modeTable()) {
    if (n == name) return mode;
    known += (known.empty() ? "" : ", ") + n;
  }
  throw std::invalid_argument("unknown stereo mode '" + name + "' (known: " + known + ")");
}

std::string stereoModeName(StereoMode mode) {
  for (const auto& [n, m] : modeTable())
    if (m == mode) return n;
  return "?";
}

std::vector<StereoMode> stereoModes() {
  std::vector<StereoMode> modes;
  for (const auto& entry : modeTable()) modes.push_back(entry.second);
  return modes;
}

StereoDisplay::StereoDisplay(vtkGenericOpenGLRenderWindow* window, vtkRenderer* renderer,
                             bool quadBufferVisual)
    : window_(window),
      renderer_(renderer),
      quadBufferVisual_(quadBufferVisual),
      eye_(vtkSmartPointer<vtkCamera>::New()),
      eyeHook_(vtkSmartPointer<vtkCallbackCommand>::New()) {
  eyeHook_->SetCallback(onRenderStart);
  eyeHook_->SetClientData(this);
  // Before the scene's own StartEvent observer (SOFTRC reads the camera there).
  renderer_->AddObserver(vtkCommand::StartEvent, eyeHook_, 1.0);
}

StereoDisplay::~StereoDisplay() { renderer_->RemoveObserver(eyeHook_); }

void StereoDisplay::setMode(StereoMode mode) {
  if (mode == StereoMode::QuadBuffer && !quadBufferVisual_)
    throw std::invalid_argument(
        "quad-buffer stereo needs a stereo visual, and this display has none");
  mode_ = mode;
  window_->SetStereoRender(mode == StereoMode::QuadBuffer ? 1 : 0);
}

void StereoDisplay::onRenderStart(vtkObject*, unsigned long, void* self, void*) {
  auto* display = static_cast<StereoDisplay*>(self);
  if (!display->quadMono_) return;
  // VTK's stereo render marks which eye it draws on the active camera.
  vtkCamera* eye = display->eye_;
  const bool left = eye->GetLeftEye() != 0;
  StereoCamera::apply(display->quadMono_, *display->quadRig_,
                      left ? StereoEye::Left : StereoEye::Right, eye);
  eye->SetLeftEye(left ? 1 : 0);
}

StereoRig StereoDisplay::currentRig(vtkCamera* mono, int width, int height) {
  const StereoRig rig = StereoCamera::rig(mono, double(height) / width, settings_);
  zeroParallax_ = rig.zeroParallaxDistance();
  return rig;
}

void StereoDisplay::render() {
  const int* size = window_->GetSize();
  const int width = size[0], height = size[1];
  // Held: while an eye is the active camera the renderer lets go of the mono one.
  const vtkSmartPointer<vtkCamera> mono = renderer_->GetActiveCamera();
  if (mode_ == StereoMode::Off || width < 2 || height < 1 || mono->GetParallelProjection()) {
    window_->Render();
    return;
  }
  if (mode_ == StereoMode::QuadBuffer)
    renderQuadBuffer(mono, width, height);
  else
    renderComposed(mono, width, height);
  renderer_->SetActiveCamera(mono);
}

void StereoDisplay::renderQuadBuffer(vtkCamera* mono, int width, int height) {
  const StereoRig rig = currentRig(mono, width, height);
  quadMono_ = mono;
  quadRig_ = &rig;
  renderer_->SetActiveCamera(eye_);
  window_->Render();  // left into back-left, right into back-right (CrystalEyes)
  quadMono_ = nullptr;
  quadRig_ = nullptr;
}

RgbaImage StereoDisplay::renderEye(vtkCamera* mono, const StereoRig& rig, StereoEye eye, int width,
                                   int height) {
  StereoCamera::apply(mono, rig, eye, eye_);
  renderer_->SetActiveCamera(eye_);
  window_->Render();
  return readWindow(window_, width, height);
}

void StereoDisplay::renderComposed(vtkCamera* mono, int windowWidth, int height) {
  const StereoOutput output = composedOutput(mode_);
  // Side by side halves the eyes: an odd window leaves its last column out.
  const int width = output == StereoOutput::SideBySideHalf ? windowWidth / 2 * 2 : windowWidth;
  const StereoRig rig = currentRig(mono, width, height);
  const RgbaImage left = renderEye(mono, rig, StereoEye::Left, width, height);
  const RgbaImage right = renderEye(mono, rig, StereoEye::Right, width, height);
  RgbaImage shown = StereoComposer::compose(output, left, right);
  for (std::size_t p = 0; p < shown.pixelCount(); ++p) shown.rgba()[4 * p + 3] = 1.0f;
  vtkNew<vtkFloatArray> pixels;
  pixels->SetNumberOfComponents(4);
  pixels->SetArray(shown.rgba().data(), static_cast<vtkIdType>(shown.rgba().size()), 1);
  window_->SetRGBAPixelData(0, 0, width - 1, height - 1, pixels, 0);
  window_->Frame();
}

}  // namespace cardio
