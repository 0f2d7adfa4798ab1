#pragma once
// The workstation's export panel (ImGui): a screenshot of the 3D view or of the whole window
// (PNG), and a movie of N R-R cycles of the 3D view or of the whole window (MP4 or, for a name
// ending in '/', a PNG sequence) at the heart's own rate or a chosen one, optionally orbiting,
// with a progress bar and Cancel. The movie runs frame by frame inside the main loop, so the
// window stays live: the panel pauses the cine clock at the next frame's cardiac time
// (io/export/MovieExport) and turns the camera; the window draws that frame as usual, and its
// pixels are encoded: the 3D view's in afterSceneRender, before the panels cover it; the whole
// window's while ImGui renders, after every panel. An MP4 of an odd-sized view drops its last
// column or row (H.264 4:2:0 needs even sizes).
#include <memory>
#include <optional>
#include <string>

#include <vtkSmartPointer.h>

#include "core/CineClock.h"
#include "io/export/MovieExport.h"

class vtkCamera;
struct ImDrawCmd;
struct ImDrawList;

namespace cardio {

class CardiacScene;

class ExportPanel {
 public:
  ExportPanel();
  ~ExportPanel();

  // Draws the panel inside the current ImGui frame; while a movie runs, sets the clock and the
  // camera for its next frame.
  void draw(CineClock& clock, CardiacScene& scene, CineClock::Clock::time_point now);
  // Call after the scene has been drawn into the window's back buffer and before the panels:
  // takes the 3D view's pixels for a pending screenshot or the running movie.
  void afterSceneRender(CardiacScene& scene);
  bool exporting() const { return movie_ && !movie_->done(); }
  // Where the panel first opens (ImGui screen pixels, its top-left) and whether collapsed.
  void setHome(float left, float top, bool collapsed) {
    home_[0] = left, home_[1] = top, startCollapsed_ = collapsed;
  }

 private:
  void drawScreenshot();
  void drawMovie(CineClock& clock, CardiacScene& scene, CineClock::Clock::time_point now);
  void start(CineClock& clock, CardiacScene& scene, CineClock::Clock::time_point now);
  // Back to the clock, camera and interpolation from before the movie.
  void restore(CineClock& clock, CardiacScene& scene);
  // Clock and camera for movie frame `frame`, which the next loop iteration draws.
  void showFrame(int frame, CineClock& clock, CardiacScene& scene,
                 CineClock::Clock::time_point now);
  // The frame just drawn, `width` x `height` from (x, y), cropped to even sides for an MP4.
  void addMovieFrame(int x, int y, int width, int height);
  // ImGui draw callback: the whole window as the movie's frame.
  static void onWindowFrame(const ImDrawList* list, const ImDrawCmd* command);

  char screenshotPath_[512] = "cardio4d-screenshot.png";
  int screenshotScope_ = 0;  // 0: 3D view, 1: whole window
  bool screenshotPending_ = false;
  char moviePath_[512] = "cardio4d-movie.mp4";
  float cycles_ = 2.0f;
  int fps_ = 25;
  bool ownRate_ = true;  // the heart's own rate (the series' R-R), else bpm_
  float bpm_ = 60.0f;
  float orbit_ = 0.0f;
  int movieScope_ = 0;  // 0: 3D view, 1: whole window
  std::string message_;
  bool messageIsError_ = false;

  std::unique_ptr<MovieExport> movie_;
  std::optional<CineClock> savedClock_;
  vtkSmartPointer<vtkCamera> startCamera_;
  bool savedInterpolation_ = true;
  int shownFrame_ = -1;     // the movie frame the clock and camera are set for
  int renderedFrame_ = -1;  // the movie frame the window drew last
  float home_[2] = {12, 152};
  bool startCollapsed_ = true;
};

}  // namespace cardio
