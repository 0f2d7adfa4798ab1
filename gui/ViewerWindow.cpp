#include "ViewerWindow.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <thread>

#include "PlaneOutlines.h"
#include "ScriptPlayer.h"
#include "StateJson.h"
#include "StudyWorkspace.h"
#include "BackBuffer.h"
#include "ecg/LiveGating.h"
#include "io/export/ImageFile.h"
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
      camera_(scene.renderer()),
      layout_(scene, options.layout),
      screenshotAtEnd_(options.screenshotAtEnd),
      stateJson_(options.stateJson) {
  if (options.renderScale < 0 || options.renderScale > 1)
    throw std::invalid_argument("the render scale must be in (0, 1] (or 0 for automatic), got " +
                                std::to_string(options.renderScale));
  fixedRenderScale_ = options.renderScale;
  openWindow(options);
  bridgeVtk();
  stereoDisplay_ = std::make_unique<StereoDisplay>(renderWindow_, scene_.renderer(), stereo_);
  if (options.stereo != StereoMode::QuadBuffer || stereo_) stereoDisplay_->setMode(options.stereo);
  initImGui();
  outlines_ = std::make_unique<PlaneOutlines>(scene_.renderer(), layout_.views());
  placePanels(options);
  // Cardiac function and the transfer-function editor.
  functionPanel_ = std::make_unique<FunctionPanel>(scene_.series(), scene_.renderer());
  layout_.addTool(functionPanel_.get());
  tfEditor_ = std::make_unique<TransferFunctionEditor>(scene_.series());
  const float panelsLeft = options.layout != "single" ? layout_.rect3dMin().x : 0;
  functionPanel_->setHome(panelsLeft + 12, layout_.rect3dMin().y + 68, true);
  tfEditor_->setHome(panelsLeft + 12, layout_.rect3dMin().y + 96, true);
  exportPanel_.setHome(panelsLeft + 12, layout_.rect3dMin().y + 152, true);
  if (!options.function.empty()) functionPanel_->start(options.function, std::nullopt);
  // Measurements and the workspace: restored now, saved as they change.
  study_ = std::make_unique<StudyWorkspace>(scene_, layout_, options.study, options.workspace);
  // Its panel below the other two, collapsed in the 3D view's corner (placePanels).
  const bool views = options.layout != "single";
  study_->setHome((views ? layout_.rect3dMin().x : 0) + 12,
                  (views ? layout_.rect3dMin().y : 0) + 124, true);
  study_->restore(clock_, CineClock::Clock::now());
  if (options.script)
    script_ = std::make_unique<ScriptPlayer>(
        *options.script, window_,
        ScriptPlayer::Callbacks{onMouseButton, onCursor, onScroll, onKey,
                                [this](const std::string& file) { scriptScreenshot_ = file; }});
  if (gating_) {
    gatedDisplay_ = std::make_unique<GatedDisplay>(scene_, *gating_);
    gatedDisplay_->calibrate(renderWindow_);
    const StepCalibration& c = gatedDisplay_->calibration();
    std::cout << "gating: step calibration from " << c.frames << " frames: " << 1000 * c.perFrameS
              << " ms + " << 1000 * c.perStepS << " ms / step\n";
  }
}

ViewerWindow::~ViewerWindow() {
  outlines_.reset();
  functionPanel_.reset();  // joins its worker; its surface leaves the renderer with the context
  layout_.releaseTextures();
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

void ViewerWindow::onKey(GLFWwindow* window, int key, int, int action, int mods) {
  if (action == GLFW_RELEASE || ImGui::GetIO().WantCaptureKeyboard) return;
  ViewerWindow& self = of(window);
  if (self.study_->key(key, mods)) return;  // undo/redo, delete, the measurement tools
  if (self.layout_.key(key)) return;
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
    self.layout_.mouseUp(button, self.cursorX_, self.cursorY_);
    self.voiBox_.release();
    return;
  }
  if (ImGui::GetIO().WantCaptureMouse) return;
  // The MPR views (and a double click anywhere) first; the camera in the 3D view.
  if (self.layout_.mouseDown(button, mods, self.cursorX_, self.cursorY_) ||
      !self.layout_.in3d(self.cursorX_, self.cursorY_))
    return;
  // The VOI box widget next: a press on one of its handles drags the VOI, not the camera.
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
  self.layout_.mouseMove(x, y);
  if (self.voiBox_.dragging()) {
    int width = 0, height = 0;
    glfwGetWindowSize(window, &width, &height);
    self.voiBox_.moveTo(self.scene_, x, y, width, height);
    return;
  }
  if (!self.camera_.dragging()) return;
  self.camera_.moveTo(x, y, static_cast<int>(self.layout_.height3d()));
}

void ViewerWindow::onScroll(GLFWwindow* window, double, double dy) {
  if (ImGui::GetIO().WantCaptureMouse) return;
  ViewerWindow& self = of(window);
  const int mods = glfwGetKey(window, GLFW_KEY_LEFT_CONTROL) == GLFW_PRESS ||
                           glfwGetKey(window, GLFW_KEY_RIGHT_CONTROL) == GLFW_PRESS
                       ? GLFW_MOD_CONTROL
                       : 0;
  if (self.layout_.scroll(self.cursorX_, self.cursorY_, dy, mods)) return;
  if (self.layout_.in3d(self.cursorX_, self.cursorY_)) self.camera_.wheel(dy);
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
  const int* viewport = renderer->GetOrigin();  // the gradient spans the 3D view's viewport
  const int viewportHeight = renderer->GetSize()[1];
  const int width = x1 - x0 + 1;
  const vtkIdType count = pixels->GetNumberOfTuples();
  vtkIdType drawn = 0;
  for (vtkIdType p = 0; p < count; ++p) {
    const double f = (y0 + static_cast<int>(p / width) + 0.5 - viewport[1]) / viewportHeight;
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
  if (script_) script_->feedImGui(ImGui::GetIO());
  ImGui::NewFrame();
  layout_.draw();
  const double fps = smoothedFrameSeconds_ > 0.0 ? 1.0 / smoothedFrameSeconds_ : 0.0;
  panel_.draw(clock_, scene_, *stereoDisplay_, fps, now);
  mprPanel_.draw(layout_, *outlines_);
  study_->drawPanel();
  functionPanel_->draw(scene_.cardiacTime());
  tfEditor_->draw(scene_);
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  voiBox_.draw(scene_, stereoDisplay_->mode() == StereoMode::Off, static_cast<int>(display.x),
               static_cast<int>(display.y));
  if (gating_) ecgPanel_.draw(*gating_, *gatedDisplay_, nowS, clock_.paused());
  exportPanel_.draw(clock_, scene_, now);
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

void ViewerWindow::saveScreenshot(const std::string& path) {
  int width = 0, height = 0;
  glfwGetFramebufferSize(window_, &width, &height);
  writeImage(readBackBuffer(0, 0, width, height), path);  // scene and panels, as drawn
  if (!std::filesystem::exists(path))
    throw std::runtime_error("cannot write the screenshot " + path);
  std::cout << "view: screenshot " << path << "\n";
}

void ViewerWindow::drawFrame(CineClock::Clock::time_point now, bool last) {
  if (gating_ && !clock_.paused()) {
    drawGatedFrame(last);
    return;
  }
  if (gating_) gatedDisplay_->paused();  // no budget while paused: full resolution
  const auto seconds = [](CineClock::Clock::time_point a) {
    return std::chrono::duration<double>(CineClock::Clock::now() - a).count();
  };
  const auto start = CineClock::Clock::now();
  // Interpolated: the continuous cardiac time (paper 3.7); else the clock's phase.
  if (scene_.temporalInterpolation())
    scene_.showCardiacTime(clock_.cardiacFraction(now));
  else
    scene_.showPhase(clock_.phaseIndex(now));
  const double scale = scene_.renderScale();
  const double renderS = renderViews();
  const double mprS = seconds(start) - renderS;
  reportFallback(scene_.fallBackOnFrameError());
  if (last && layout_.show3d()) reportHeartFootprint();
  const double nowS = std::chrono::duration<double>(now.time_since_epoch()).count();
  if (gating_) gating_->poll(nowS);  // paused: the strip chart goes on
  const auto overlay = CineClock::Clock::now();
  drawOverlay(now, nowS);
  saveScreenshots(last);
  const double overlayS = seconds(overlay);
  const auto swap = CineClock::Clock::now();
  glfwSwapBuffers(window_);
  const double swapS = seconds(swap);
  if (gating_) reportGating(last);
  controlRenderScale(renderS, seconds(start) - renderS);
  // Playing frames after the first (which makes the phases resident), as the closing rate.
  if (clock_.paused() || firstDrawn_ == CineClock::Clock::time_point{}) return;
  frameTimes_.mprS += mprS;
  frameTimes_.renderS += renderS;
  frameTimes_.overlayS += overlayS;
  frameTimes_.swapS += swapS;
  frameTimes_.scale += scale;
  ++frameTimes_.frames;
}

void ViewerWindow::controlRenderScale(double renderS, double otherS) {
  const bool moving = !clock_.paused() || camera_.dragging();
  if (!moving || !layout_.show3d() || scene_.mapper() != SceneMapper::Hwrc) {
    renderScaleControl_.idle();
    scene_.setRenderScale(1.0);
    return;
  }
  if (fixedRenderScale_ > 0) {
    scene_.setRenderScale(fixedRenderScale_);
    return;
  }
  // The budget: one phase interval, the rate the heart plays its phases.
  const double budgetS = clock_.rrIntervalMs() / 1000.0 / static_cast<double>(clock_.phaseCount());
  scene_.setRenderScale(renderScaleControl_.update(renderS, otherS, budgetS));
}

void ViewerWindow::reportFrameTimes(int frames) const {
  const FrameTimes& t = frameTimes_;
  if (t.frames == 0 || frames <= 2) return;
  const double n = t.frames;
  std::cout << "view: playing frames ms: mpr " << 1000 * t.mprS / n << ", 3d "
            << 1000 * t.renderS / n << ", panels " << 1000 * t.overlayS / n << ", swap "
            << 1000 * t.swapS / n << "; mean render scale " << t.scale / n << "\n";
}

double ViewerWindow::renderViews() {
  int width = 0, height = 0;
  glfwGetFramebufferSize(window_, &width, &height);
  const int* size = renderWindow_->GetSize();
  if (size[0] != width || size[1] != height) renderWindow_->SetSize(width, height);
  layout_.setWholeWindow3d(stereoDisplay_->mode() != StereoMode::Off);
  layout_.arrange(width, height);
  layout_.update({scene_.cardiacTime(), scene_.temporalInterpolation(), scene_.shownPhase()});
  study_->frame(clock_, CineClock::Clock::now());  // ROI statistics of this frame, autosave
  outlines_->update();
  functionPanel_->update(scene_.shownPhase());
  if (!layout_.show3d()) return 0;
  const auto start = CineClock::Clock::now();
  stereoDisplay_->render();
  exportPanel_.afterSceneRender(scene_);  // the 3D view, before the panels cover it
  renderWindow_->WaitForCompletion();     // glFinish: the render time, not the time to queue it
  return std::chrono::duration<double>(CineClock::Clock::now() - start).count();
}

void ViewerWindow::saveScreenshots(bool last) {
  if (!scriptScreenshot_.empty()) saveScreenshot(scriptScreenshot_);
  scriptScreenshot_.clear();
  if (last && !screenshot_.empty()) saveScreenshot(screenshot_);
  if (last && !screenshotAtEnd_.empty()) saveScreenshot(screenshotAtEnd_);
}

void ViewerWindow::placePanels(const ViewerWindowOptions& options) {
  // Multi-view layouts: both panels collapsed in the 3D view's top corners, the views free.
  layout_.arrange(options.width, options.height);
  const bool views = options.layout != "single";
  const float left = views ? layout_.rect3dMin().x : 0, top = views ? layout_.rect3dMin().y : 0;
  panel_.setHome(left + 12, top + 12, views);
  mprPanel_.setHome(left + 12, top + 40, true);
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
  renderViews();
  renderWindow_->WaitForCompletion();  // glFinish: the render time, not the time to queue it
  const double renderedS = EcgSource::nowS();
  reportFallback(scene_.fallBackOnFrameError());
  if (last && layout_.show3d()) reportHeartFootprint();
  drawOverlay(now, startS);
  saveScreenshots(last);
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
  int frame = 0;
  for (; !glfwWindowShouldClose(window_); ++frame) {
    if (exitAfterFrames_ > 0 && frame >= exitAfterFrames_) break;
    glfwPollEvents();
    const auto now = CineClock::Clock::now();
    if (script_) script_->step(now);
    const bool scriptDone = script_ && script_->done();
    // A --function measurement under way holds the window open past --exit-after-seconds.
    const bool timeUp = exitAfterSeconds_ > 0 &&
                        std::chrono::duration<double>(now - begin).count() >= exitAfterSeconds_ &&
                        !functionPanel_->running();
    const double seconds = std::chrono::duration<double>(now - last).count();
    last = now;
    // Exponential smoothing over roughly the last ten frames.
    smoothedFrameSeconds_ =
        smoothedFrameSeconds_ > 0.0 ? 0.9 * smoothedFrameSeconds_ + 0.1 * seconds : seconds;
    drawFrame(now, timeUp || scriptDone || (exitAfterFrames_ > 0 && frame + 1 == exitAfterFrames_));
    if (frame == 0) firstDrawn_ = CineClock::Clock::now();
    if (timeUp || scriptDone) {
      ++frame;
      break;
    }
  }
  // The frame rate the window reached, for scripts (the panel shows it smoothed); the first
  // frame, which makes the phases resident, left out of the rate.
  const auto end = CineClock::Clock::now();
  std::cout << "view: " << frame << " frames in "
            << std::chrono::duration<double>(end - begin).count() << " s";
  if (frame > 2)
    std::cout << ", " << (frame - 1) / std::chrono::duration<double>(end - firstDrawn_).count()
              << " frames/s after the first";
  std::cout << "\n";
  reportFrameTimes(frame);
  study_->close(clock_, CineClock::Clock::now());
  if (!stateJson_.empty()) writeStateJson(stateJson_, layout_, scene_.renderScale());
  return 0;
}

}  // namespace cardio
