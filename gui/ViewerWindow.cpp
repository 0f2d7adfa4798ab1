#include "ViewerWindow.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <thread>

#include "ecg/LiveGating.h"
#include "render/CardiacScene.h"
#include "render/GatedDisplay.h"

namespace cardio {
namespace {

std::string lastGlfwError;

void recordGlfwError(int, const char* description) { lastGlfwError = description; }

std::vector<double> phasePercents(const CardiacScene& scene) {
  std::vector<double> percent;
  for (std::size_t k = 0; k < scene.phaseCount(); ++k) percent.push_back(scene.phasePercent(k));
  return percent;
}

GLFWwindow* createWindow(const ViewerWindowOptions& options, bool stereo) {
  glfwDefaultWindowHints();
  // VTK 9.1's OpenGL2 backend needs a 3.2 core context.
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 2);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_STEREO, stereo ? GLFW_TRUE : GLFW_FALSE);
  return glfwCreateWindow(options.width, options.height, options.title.c_str(), nullptr, nullptr);
}

}  // namespace

ViewerWindow::ViewerWindow(CardiacScene& scene, const ViewerWindowOptions& options)
    : scene_(scene),
      exitAfterFrames_(options.exitAfterFrames),
      exitAfterSeconds_(options.exitAfterSeconds),
      screenshot_(options.screenshot),
      gating_(options.gating),
      clock_(phasePercents(scene), 60000.0 / scene.rrIntervalMs(), CineClock::Clock::now()),
      camera_(scene.renderer()) {
  openWindow(options);
  bridgeVtk();
  stereoDisplay_ = std::make_unique<StereoDisplay>(renderWindow_, scene_.renderer(), stereo_);
  if (options.stereo != StereoMode::QuadBuffer || stereo_) stereoDisplay_->setMode(options.stereo);
  initImGui();
  if (gating_) {
    gatedDisplay_ = std::make_unique<GatedDisplay>(scene_, *gating_);
    gatedDisplay_->calibrate(renderWindow_);
    const StepCalibration& c = gatedDisplay_->calibration();
    std::cout << "gating: step calibration from " << c.frames << " frames: " << 1000 * c.perFrameS
              << " ms + " << 1000 * c.perStepS << " ms / step\n";
  }
}

ViewerWindow::~ViewerWindow() {
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  stereoDisplay_.reset();
  // VTK frees its GL resources while the context still exists.
  renderWindow_->RemoveRenderer(scene_.renderer());
  renderWindow_->Finalize();
  renderWindow_ = nullptr;
  glfwDestroyWindow(window_);
  glfwTerminate();
}

void ViewerWindow::openWindow(const ViewerWindowOptions& options) {
  glfwSetErrorCallback(recordGlfwError);
  // X connections are sometimes refused for a moment (see render/SharedXDisplay.h): retry.
  bool initialised = false;
  for (int attempt = 0; attempt < 50 && !initialised; ++attempt) {
    initialised = glfwInit();
    if (!initialised) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  if (!initialised) throw NoWindowError("no display (GLFW: " + lastGlfwError + ")");
  if (options.stereo == StereoMode::QuadBuffer) {
    window_ = createWindow(options, true);
    if (!window_)
      std::cerr << "view: quad-buffer stereo is not available on this display (" << lastGlfwError
                << "): showing mono (the panel offers anaglyph, side-by-side and interlaced)\n";
    stereo_ = window_ != nullptr;
  }
  if (!window_) window_ = createWindow(options, false);
  if (!window_) {
    const std::string why = lastGlfwError;
    glfwTerminate();
    throw NoWindowError("cannot open an OpenGL 3.2 core window (GLFW: " + why + ")");
  }
  glfwSetWindowUserPointer(window_, this);
  glfwGetCursorPos(window_, &cursorX_, &cursorY_);
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(1);
  // Ours first: ImGui's backend chains to them after it has seen the event.
  glfwSetKeyCallback(window_, onKey);
  glfwSetMouseButtonCallback(window_, onMouseButton);
  glfwSetCursorPosCallback(window_, onCursor);
  glfwSetScrollCallback(window_, onScroll);
}

void ViewerWindow::bridgeVtk() {
  renderWindow_ = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  renderWindow_->SetOwnContext(false);
  // GLFW's context stays current for the whole run: there is only this window.
  renderWindow_->SetIsCurrent(true);
  renderWindow_->SetFrameBlitModeToBlitToCurrent();
  if (stereo_) {
    renderWindow_->SetStereoCapableWindow(1);
    renderWindow_->SetStereoTypeToCrystalEyes();  // StereoDisplay turns stereo rendering on
  }
  // HWRC reads the opaque depth, which it does not get from a multisampled framebuffer.
  renderWindow_->SetMultiSamples(0);
  renderWindow_->InitializeFromCurrentContext();
  renderWindow_->AddRenderer(scene_.renderer());
  int width = 0, height = 0;
  glfwGetFramebufferSize(window_, &width, &height);
  renderWindow_->SetSize(width, height);
  reportFallback(scene_.fallBackIfUnsupported(renderWindow_));
}

void ViewerWindow::reportFallback(const std::string& message) {
  if (!message.empty()) std::cerr << "view: " << message << "\n";
}

void ViewerWindow::initImGui() {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini next to the user's files
  ImGui::StyleColorsDark();
  ImGui::GetStyle().WindowRounding = 4.0f;
  ImGui::GetStyle().Colors[ImGuiCol_WindowBg].w = 0.85f;
  ImGui_ImplGlfw_InitForOpenGL(window_, true);
  ImGui_ImplOpenGL3_Init("#version 150");
}

ViewerWindow& ViewerWindow::of(GLFWwindow* window) {
  return *static_cast<ViewerWindow*>(glfwGetWindowUserPointer(window));
}

void ViewerWindow::onKey(GLFWwindow* window, int key, int, int action, int) {
  if (action == GLFW_RELEASE || ImGui::GetIO().WantCaptureKeyboard) return;
  ViewerWindow& self = of(window);
  const auto now = CineClock::Clock::now();
  switch (key) {
    case GLFW_KEY_SPACE:
      if (action != GLFW_PRESS) break;
      if (self.clock_.paused())
        self.clock_.resume(now);
      else
        self.clock_.pause(now);
      break;
    case GLFW_KEY_LEFT:
      self.clock_.stepPhase(-1);
      break;
    case GLFW_KEY_RIGHT:
      self.clock_.stepPhase(1);
      break;
    case GLFW_KEY_M:
      if (action == GLFW_PRESS) self.scene_.cycleMapper();
      break;
    case GLFW_KEY_I:
      if (action == GLFW_PRESS)
        self.scene_.setTemporalInterpolation(!self.scene_.temporalInterpolation());
      break;
    case GLFW_KEY_ESCAPE:
    case GLFW_KEY_Q:
      glfwSetWindowShouldClose(window, GLFW_TRUE);
      break;
    default:
      break;
  }
}

void ViewerWindow::onMouseButton(GLFWwindow* window, int button, int action, int mods) {
  ViewerWindow& self = of(window);
  if (action == GLFW_RELEASE) {
    self.camera_.end();
    self.voiBox_.release();
    return;
  }
  if (ImGui::GetIO().WantCaptureMouse) return;
  // The VOI box widget first: a press on one of its handles drags the VOI, not the camera.
  int width = 0, height = 0;
  glfwGetWindowSize(window, &width, &height);
  if (button == GLFW_MOUSE_BUTTON_LEFT &&
      self.voiBox_.press(self.scene_, self.stereoDisplay_->mode() == StereoMode::Off, self.cursorX_,
                         self.cursorY_, mods & GLFW_MOD_SHIFT, width, height))
    return;
  using Drag = CameraControl::Drag;
  Drag drag = Drag::none;
  if (button == GLFW_MOUSE_BUTTON_LEFT)
    drag = (mods & GLFW_MOD_SHIFT) ? Drag::pan : Drag::rotate;
  else if (button == GLFW_MOUSE_BUTTON_RIGHT)
    drag = Drag::dolly;
  else if (button == GLFW_MOUSE_BUTTON_MIDDLE)
    drag = Drag::pan;
  // Where the cursor was when the button went down, not where it is now: a slow frame
  // delivers a whole drag in one poll.
  self.camera_.begin(drag, self.cursorX_, self.cursorY_);
}

void ViewerWindow::onCursor(GLFWwindow* window, double x, double y) {
  ViewerWindow& self = of(window);
  self.cursorX_ = x;
  self.cursorY_ = y;
  int width = 0, height = 0;
  glfwGetWindowSize(window, &width, &height);
  if (self.voiBox_.dragging()) {
    self.voiBox_.moveTo(self.scene_, x, y, width, height);
    return;
  }
  if (!self.camera_.dragging()) return;
  self.camera_.moveTo(x, y, height);
}

void ViewerWindow::onScroll(GLFWwindow* window, double, double dy) {
  if (ImGui::GetIO().WantCaptureMouse) return;
  of(window).camera_.wheel(dy);
}

void ViewerWindow::reportHeartFootprint() {
  vtkRenderer* renderer = scene_.renderer();
  const std::array<double, 6>& box = scene_.heartBounds();
  const int* size = renderWindow_->GetSize();
  double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
  for (int corner = 0; corner < 8; ++corner) {
    renderer->SetWorldPoint(box[corner & 1], box[2 + ((corner >> 1) & 1)],
                            box[4 + ((corner >> 2) & 1)], 1.0);
    renderer->WorldToDisplay();
    const double* d = renderer->GetDisplayPoint();
    for (int a = 0; a < 2; ++a) lo[a] = std::min(lo[a], d[a]), hi[a] = std::max(hi[a], d[a]);
  }
  const int x0 = std::clamp(static_cast<int>(lo[0]), 0, size[0] - 1);
  const int x1 = std::clamp(static_cast<int>(hi[0]), 0, size[0] - 1);
  const int y0 = std::clamp(static_cast<int>(lo[1]), 0, size[1] - 1);
  const int y1 = std::clamp(static_cast<int>(hi[1]), 0, size[1] - 1);
  vtkNew<vtkUnsignedCharArray> pixels;
  renderWindow_->GetPixelData(x0, y0, x1, y1, 0, pixels, 0);
  // The background: a vertical gradient from Background (bottom) to Background2 (top).
  const double* bottom = renderer->GetBackground();
  const double* top = renderer->GetGradientBackground() ? renderer->GetBackground2() : bottom;
  const int width = x1 - x0 + 1;
  const vtkIdType count = pixels->GetNumberOfTuples();
  vtkIdType drawn = 0;
  for (vtkIdType p = 0; p < count; ++p) {
    const double f = (y0 + static_cast<int>(p / width) + 0.5) / size[1];
    for (int ch = 0; ch < 3; ++ch)
      if (std::abs(pixels->GetValue(3 * p + ch) -
                   255.0 * (bottom[ch] + f * (top[ch] - bottom[ch]))) > 3.0) {
        ++drawn;
        break;
      }
  }
  std::cout << "view: the last frame drew " << drawn << " of the " << count
            << " pixels in the heart's footprint\n";
}

void ViewerWindow::drawOverlay(CineClock::Clock::time_point now, double nowS) {
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
  const double fps = smoothedFrameSeconds_ > 0.0 ? 1.0 / smoothedFrameSeconds_ : 0.0;
  panel_.draw(clock_, scene_, *stereoDisplay_, fps, now);
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  voiBox_.draw(scene_, stereoDisplay_->mode() == StereoMode::Off, static_cast<int>(display.x),
               static_cast<int>(display.y));
  if (gating_) ecgPanel_.draw(*gating_, *gatedDisplay_, nowS, clock_.paused());
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

void ViewerWindow::saveScreenshot(const std::string& path) {
  // GL entry points past 1.1 come from the context (GLFW's loader), not from libGL's exports.
  using BindFramebuffer = void (*)(unsigned, unsigned);
  using ReadPixels = void (*)(int, int, int, int, unsigned, unsigned, void*);
  using ReadBuffer = void (*)(unsigned);
  const auto bind = reinterpret_cast<BindFramebuffer>(glfwGetProcAddress("glBindFramebuffer"));
  const auto read = reinterpret_cast<ReadPixels>(glfwGetProcAddress("glReadPixels"));
  const auto buffer = reinterpret_cast<ReadBuffer>(glfwGetProcAddress("glReadBuffer"));
  constexpr unsigned kReadFramebuffer = 0x8CA8, kBack = 0x0405, kRgb = 0x1907,
                     kUnsignedByte = 0x1401;
  int width = 0, height = 0;
  glfwGetFramebufferSize(window_, &width, &height);
  vtkNew<vtkImageData> image;
  image->SetDimensions(width, height, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  bind(kReadFramebuffer, 0);  // the window's own, where ImGui drew over VTK's blit
  buffer(kBack);
  read(0, 0, width, height, kRgb, kUnsignedByte,
       image->GetScalarPointer());  // rows bottom up, as VTK's
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(image);
  writer->Write();
  if (writer->GetErrorCode() != 0 || !std::filesystem::exists(path))
    throw std::runtime_error("cannot write the screenshot " + path);
  std::cout << "view: screenshot " << path << "\n";
}

void ViewerWindow::drawFrame(CineClock::Clock::time_point now, bool last) {
  if (gating_ && !clock_.paused()) {
    drawGatedFrame(last);
    return;
  }
  if (gating_) gatedDisplay_->paused();  // no budget while paused: full resolution
  // Interpolated: the continuous cardiac time (paper 3.7); else the clock's phase.
  if (scene_.temporalInterpolation())
    scene_.showCardiacTime(clock_.cardiacFraction(now));
  else
    scene_.showPhase(clock_.phaseIndex(now));
  int width = 0, height = 0;
  glfwGetFramebufferSize(window_, &width, &height);
  const int* size = renderWindow_->GetSize();
  if (size[0] != width || size[1] != height) renderWindow_->SetSize(width, height);
  stereoDisplay_->render();
  reportFallback(scene_.fallBackOnFrameError());
  if (last) reportHeartFootprint();
  const double nowS = std::chrono::duration<double>(now.time_since_epoch()).count();
  if (gating_) gating_->poll(nowS);  // paused: the strip chart goes on
  drawOverlay(now, nowS);
  if (last && !screenshot_.empty()) saveScreenshot(screenshot_);
  glfwSwapBuffers(window_);
  if (gating_) reportGating(last);
}

void ViewerWindow::drawGatedFrame(bool last) {
  const auto now = CineClock::Clock::now();
  const double startS = std::chrono::duration<double>(now.time_since_epoch()).count();
  GateFrame frame = gatedDisplay_->begin(startS);
  // The cine clock shows what the gating shows (main panel's phase and HR; pausing freezes it).
  const double rrS = gating_->intervalS();
  clock_ = CineClock(phasePercents(scene_), 60 / rrS,
                     now - std::chrono::duration_cast<CineClock::Clock::duration>(
                               std::chrono::duration<double>(frame.shown.fraction * rrS)));
  int width = 0, height = 0;
  glfwGetFramebufferSize(window_, &width, &height);
  const int* size = renderWindow_->GetSize();
  if (size[0] != width || size[1] != height) renderWindow_->SetSize(width, height);
  stereoDisplay_->render();
  renderWindow_->WaitForCompletion();  // glFinish: the render time, not the time to queue it
  const double renderedS = EcgSource::nowS();
  reportFallback(scene_.fallBackOnFrameError());
  if (last) reportHeartFootprint();
  drawOverlay(now, startS);
  if (last && !screenshot_.empty()) saveScreenshot(screenshot_);
  glfwSwapBuffers(window_);
  renderWindow_->WaitForCompletion();  // on screen (as far as the GL can tell)
  gatedDisplay_->end(frame, renderedS, EcgSource::nowS());
  reportGating(last);
}

void ViewerWindow::reportGating(bool last) {
  const int gated = gating_->gated() ? 1 : 0;
  if (gated != reportedGated_) {
    reportedGated_ = gated;
    if (gated)
      std::cout << "gating: gated (" << gating_->heartRateBpm() << " bpm)\n";
    else
      std::cout << "gating: free-running at " << gating_->heartRateBpm()
                << " bpm: " << gating_->freeRunReason() << "\n";
  }
  if (!last) return;
  const LiveGatingOptions& o = gating_->options();
  std::cout << "gating: summary mode="
            << (o.clock.mode == GatingMode::Delayed ? "delayed" : "predictive")
            << " detector=" << o.detector << " source_state=" << toString(gating_->source().state())
            << " beats=" << gating_->beats() << " mean_hr_bpm=" << gating_->meanHeartRateBpm()
            << " frames_gated=" << gating_->framesGated()
            << " frames_free=" << gating_->framesFree() << " fallbacks=" << gating_->fallbacks()
            << " resumes=" << gating_->resumes()
            << " latency_ms=" << 1000 * gatedDisplay_->latencyS()
            << " step=" << gatedDisplay_->setting().step << "\n";
}

int ViewerWindow::run() {
  if (gating_) gating_->start();
  const auto begin = CineClock::Clock::now();
  auto last = begin;
  for (int frame = 0; !glfwWindowShouldClose(window_); ++frame) {
    if (exitAfterFrames_ > 0 && frame >= exitAfterFrames_) break;
    glfwPollEvents();
    const auto now = CineClock::Clock::now();
    const bool timeUp = exitAfterSeconds_ > 0 &&
                        std::chrono::duration<double>(now - begin).count() >= exitAfterSeconds_;
    const double seconds = std::chrono::duration<double>(now - last).count();
    last = now;
    // Exponential smoothing over roughly the last ten frames.
    smoothedFrameSeconds_ =
        smoothedFrameSeconds_ > 0.0 ? 0.9 * smoothedFrameSeconds_ + 0.1 * seconds : seconds;
    drawFrame(now, timeUp || (exitAfterFrames_ > 0 && frame + 1 == exitAfterFrames_));
    if (timeUp) break;
  }
  return 0;
}

}  // namespace cardio
