#pragma once
// One movie export as a state machine that whoever renders drives frame by frame: the command
// in a loop, the viewer one frame per main-loop iteration so its UI stays live. It says which
// cardiac time and camera azimuth the next frame shows, takes the rendered frame, and finishes
// or abandons the sink. Frame i is at movie time i / fps; the heart beats at the plan's R-R, so
// its cardiac time is the fraction (i / fps) / RR wrapped into [0, 1); an orbit turns the camera
// by orbitDegrees * i / frames (a full 360 degree orbit loops without a repeated frame).
#include <memory>

#include "io/export/FrameSink.h"

namespace cardio {

struct MoviePlan {
  double cycles = 1.0;     // R-R cycles the movie lasts
  double rrSeconds = 0.8;  // the heart's R-R interval: 60 / heart rate
  double fps = 25.0;
  double orbitDegrees = 0.0;  // camera turn about the view-up axis over the whole movie

  // round(cycles * rrSeconds * fps), at least 1.
  int frameCount() const;
  // Throws std::invalid_argument naming the bad value.
  void validate() const;
};

class MovieExport {
 public:
  // Throws std::invalid_argument for a bad plan or a missing sink.
  MovieExport(const MoviePlan& plan, std::unique_ptr<FrameSink> sink);

  const MoviePlan& plan() const { return plan_; }
  int frameCount() const { return frames_; }
  int framesAdded() const { return added_; }
  // All frames added and the sink finished, or cancelled.
  bool done() const { return finished_ || cancelled_; }
  bool finished() const { return finished_; }
  bool cancelled() const { return cancelled_; }
  double progress() const { return double(added_) / frames_; }

  // The next frame's cardiac time (fraction of R-R in [0, 1)) and camera turn, degrees.
  double nextCardiacTime() const { return cardiacTime(added_); }
  double nextAzimuth() const { return azimuth(added_); }
  double cardiacTime(int frame) const;
  double azimuth(int frame) const;

  // The next frame; after the last one the sink is finished. Throws std::logic_error when done.
  void addFrame(const RgbaImage& frame);
  // Stops and removes the partial output (FrameSink::abandon).
  void cancel();
  const FrameSink& sink() const { return *sink_; }

 private:
  MoviePlan plan_;
  std::unique_ptr<FrameSink> sink_;
  int frames_;
  int added_ = 0;
  bool finished_ = false, cancelled_ = false;
};

}  // namespace cardio
