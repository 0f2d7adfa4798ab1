#include "ExportPanel.h"

#include <GLFW/glfw3.h>
#include <imgui.h>
#include <vtkCamera.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <vector>

#include "BackBuffer.h"
#include "io/export/ImageFile.h"
#include "render/CardiacScene.h"
#include "render/FloatTarget.h"

namespace cardio {

namespace fs = std::filesystem;
namespace {

struct Rect {
  int x, y, width, height;
};

// The 3D view's pixels in the window: its renderer's viewport.
Rect viewRect(CardiacScene& scene) {
  vtkRenderer* renderer = scene.renderer();
  const int* size = renderer->GetRenderWindow()->GetSize();
  const double* v = renderer->GetViewport();
  const int x0 = static_cast<int>(std::lround(v[0] * size[0]));
  const int y0 = static_cast<int>(std::lround(v[1] * size[1]));
  const int x1 = static_cast<int>(std::lround(v[2] * size[0]));
  const int y1 = static_cast<int>(std::lround(v[3] * size[1]));
  return {x0, y0, x1 - x0, y1 - y0};
}

// The whole window, panels included, read while ImGui renders: a callback at the end of the
// foreground draw list runs after every panel is drawn. Its outcome is shown on the next frame.
struct WindowShot {
  std::string path, outcome;
  bool failed = false;
};

void onWholeWindow(const ImDrawList*, const ImDrawCmd* command) {
  auto* shot = static_cast<WindowShot*>(command->UserCallbackData);
  int width = 0, height = 0;
  glfwGetFramebufferSize(glfwGetCurrentContext(), &width, &height);
  try {
    writeImage(readBackBuffer(0, 0, width, height), shot->path);
    shot->outcome = "window saved to " + shot->path + " (PNG)";
    shot->failed = false;
  } catch (const std::exception& e) {
    shot->outcome = e.what();
    shot->failed = true;
  }
}

WindowShot windowShot;

}  // namespace

ExportPanel::ExportPanel() = default;
ExportPanel::~ExportPanel() = default;

void ExportPanel::draw(CineClock& clock, CardiacScene& scene, CineClock::Clock::time_point now) {
  ImGui::SetNextWindowPos(ImVec2(home_[0], home_[1]), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowCollapsed(startCollapsed_, ImGuiCond_FirstUseEver);
  ImGui::Begin("export");
  if (!windowShot.outcome.empty()) {
    message_ = windowShot.outcome;
    messageIsError_ = windowShot.failed;
    windowShot.outcome.clear();
  }
  drawScreenshot();
  ImGui::Separator();
  drawMovie(clock, scene, now);
  if (!message_.empty()) {
    if (messageIsError_)
      ImGui::TextColored(ImVec4(1.0f, 0.4f, 0.3f, 1.0f), "%s", message_.c_str());
    else
      ImGui::TextWrapped("%s", message_.c_str());
  }
  ImGui::End();
}

void ExportPanel::drawScreenshot() {
  ImGui::InputText("picture##path", screenshotPath_, sizeof screenshotPath_);
  ImGui::RadioButton("3D view", &screenshotScope_, 0);
  ImGui::SameLine();
  ImGui::RadioButton("whole window", &screenshotScope_, 1);
  ImGui::SameLine();
  // The 3D view in linear float (drawn again through a float target); PNG is what is shown.
  bool exr = fs::path(screenshotPath_).extension() == ".exr";
  if (ImGui::Checkbox("EXR", &exr)) {
    const std::string path = fs::path(screenshotPath_).replace_extension(exr ? ".exr" : ".png");
    std::snprintf(screenshotPath_, sizeof screenshotPath_, "%s", path.c_str());
  }
  if (exr) screenshotScope_ = 0;  // the window's panels exist only in 8 bits
  ImGui::SameLine();
  if (!ImGui::Button("Screenshot")) return;
  if (screenshotScope_ == 0) {
    screenshotPending_ = true;  // taken after the next scene render, before the panels
    return;
  }
  windowShot.path = screenshotPath_;
  ImGui::GetForegroundDrawList()->AddCallback(onWholeWindow, &windowShot);
}

void ExportPanel::drawMovie(CineClock& clock, CardiacScene& scene,
                            CineClock::Clock::time_point now) {
  if (exporting()) {
    const MovieExport& m = *movie_;
    const std::string label =
        std::to_string(m.framesAdded()) + " / " + std::to_string(m.frameCount()) + " frames";
    ImGui::ProgressBar(static_cast<float>(m.progress()), ImVec2(-1, 0), label.c_str());
    if (ImGui::Button("Cancel")) {
      movie_->cancel();
      message_ = "movie cancelled: " + m.sink().path() + " removed";
      messageIsError_ = false;
      restore(clock, scene);
      return;
    }
    // The whole window is read while ImGui renders, after this: that frame is one further on.
    bool queued = false;
    if (movieScope_ == 1 && renderedFrame_ == m.framesAdded()) {
      ImGui::GetForegroundDrawList()->AddCallback(onWindowFrame, this);
      queued = true;
    }
    const int next = m.framesAdded() + (queued ? 1 : 0);
    if (next < m.frameCount()) showFrame(next, clock, scene, now);
    return;
  }
  if (movie_ && movie_->done()) {  // just finished (or failed): hand the viewer back
    restore(clock, scene);
    movie_.reset();
  }
  ImGui::InputText("movie", moviePath_, sizeof moviePath_);
  ImGui::TextDisabled("a .mp4, or a folder/ for PNG frames");
  ImGui::InputFloat("R-R cycles", &cycles_, 0.5f, 1.0f, "%.1f");
  ImGui::InputInt("fps", &fps_);
  ImGui::Checkbox("heart's own rate", &ownRate_);
  if (!ownRate_) ImGui::SliderFloat("bpm##movie", &bpm_, 30.0f, 180.0f, "%.0f");
  ImGui::SliderFloat("orbit (deg)", &orbit_, 0.0f, 360.0f, "%.0f");
  ImGui::RadioButton("3D view##movie", &movieScope_, 0);
  ImGui::SameLine();
  ImGui::RadioButton("whole window##movie", &movieScope_, 1);
  ImGui::SameLine();
  if (ImGui::Button("Export movie")) start(clock, scene, now);
}

void ExportPanel::start(CineClock& clock, CardiacScene& scene, CineClock::Clock::time_point now) {
  try {
    MoviePlan plan;
    plan.cycles = cycles_;
    plan.fps = fps_;
    plan.rrSeconds = ownRate_ ? scene.rrIntervalMs() / 1000.0 : 60.0 / bpm_;
    plan.orbitDegrees = orbit_;
    Rect view = viewRect(scene);
    if (movieScope_ == 1) {
      view = {0, 0, 0, 0};
      glfwGetFramebufferSize(glfwGetCurrentContext(), &view.width, &view.height);
    }
    MovieFormat format;
    format.fps = fps_;
    format.width = view.width;
    format.height = view.height;
    if (!isSequenceFolder(moviePath_)) {
      format.width -= format.width % 2;
      format.height -= format.height % 2;
    }
    movie_ = std::make_unique<MovieExport>(plan, openFrameSink(moviePath_, format));
  } catch (const std::exception& e) {
    message_ = e.what();
    messageIsError_ = true;
    return;
  }
  savedClock_ = clock;
  savedInterpolation_ = scene.temporalInterpolation();
  scene.setTemporalInterpolation(true);
  startCamera_ = vtkSmartPointer<vtkCamera>::New();
  startCamera_->DeepCopy(scene.renderer()->GetActiveCamera());
  message_.clear();
  renderedFrame_ = -1;
  showFrame(0, clock, scene, now);
}

void ExportPanel::showFrame(int frame, CineClock& clock, CardiacScene& scene,
                            CineClock::Clock::time_point now) {
  // The clock, paused at the frame's cardiac time, is what the window shows.
  std::vector<double> percent;
  for (std::size_t k = 0; k < clock.phaseCount(); ++k) percent.push_back(clock.phasePercent(k));
  const double rrS = movie_->plan().rrSeconds;
  clock = CineClock(percent, 60.0 / rrS,
                    now - std::chrono::duration_cast<CineClock::Clock::duration>(
                              std::chrono::duration<double>(movie_->cardiacTime(frame) * rrS)));
  clock.pause(now);
  vtkCamera* camera = scene.renderer()->GetActiveCamera();
  camera->DeepCopy(startCamera_);
  camera->Azimuth(movie_->azimuth(frame));  // about the view-up axis through the focal point
  shownFrame_ = frame;
}

void ExportPanel::restore(CineClock& clock, CardiacScene& scene) {
  if (savedClock_) clock = *savedClock_;
  savedClock_.reset();
  scene.setTemporalInterpolation(savedInterpolation_);
  if (startCamera_) scene.renderer()->GetActiveCamera()->DeepCopy(startCamera_);
  startCamera_ = nullptr;
  shownFrame_ = renderedFrame_ = -1;
}

void ExportPanel::afterSceneRender(CardiacScene& scene) {
  renderedFrame_ = shownFrame_;
  const Rect view = viewRect(scene);
  if (screenshotPending_) {
    screenshotPending_ = false;
    try {
      // EXR: the linear float colour, drawn again through a float target; PNG: what is shown.
      const bool exr = fs::path(screenshotPath_).extension() == ".exr";
      writeImage(exr ? renderFloat(scene.renderer())
                     : readBackBuffer(view.x, view.y, view.width, view.height),
                 screenshotPath_);
      message_ =
          std::string("3D view saved to ") + screenshotPath_ + (exr ? " (EXR, float)" : " (PNG)");
      messageIsError_ = false;
    } catch (const std::exception& e) {
      message_ = e.what();
      messageIsError_ = true;
    }
  }
  if (exporting() && movieScope_ == 0 && renderedFrame_ == movie_->framesAdded())
    addMovieFrame(view.x, view.y, view.width, view.height);
}

void ExportPanel::onWindowFrame(const ImDrawList*, const ImDrawCmd* command) {
  auto* panel = static_cast<ExportPanel*>(command->UserCallbackData);
  int width = 0, height = 0;
  glfwGetFramebufferSize(glfwGetCurrentContext(), &width, &height);
  if (panel->exporting()) panel->addMovieFrame(0, 0, width, height);
}

void ExportPanel::addMovieFrame(int x, int y, int width, int height) {
  const bool mp4 = !isSequenceFolder(moviePath_);
  try {
    movie_->addFrame(
        readBackBuffer(x, y, width - (mp4 ? width % 2 : 0), height - (mp4 ? height % 2 : 0)));
    if (movie_->finished()) {
      message_ =
          "movie: " + std::to_string(movie_->frameCount()) + " frames -> " + movie_->sink().path();
      messageIsError_ = false;
    }
  } catch (const std::exception& e) {
    movie_->cancel();  // e.g. the window was resized: the partial file goes
    message_ = e.what();
    messageIsError_ = true;
  }
}

}  // namespace cardio
