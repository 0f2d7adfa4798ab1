#pragma once
// What a movie file holds, read back through libavformat and decoded with libavcodec: the
// first video stream's decoded frame count (every packet decoded, so it counts frames, not
// index entries), size, frame rate and duration. The tests check exports with it and
// `cardio4d movie` prints it.
#include <string>

#include "core/raycast/RgbaImage.h"

namespace cardio {

struct MovieProbe {
  int frames = 0;
  int width = 0, height = 0;
  double fps = 0.0;        // the stream's average frame rate
  double durationS = 0.0;  // the stream's duration (the container's when the stream has none)
  std::string codec;       // e.g. "h264"

  // Throws std::runtime_error naming the file when it cannot be opened or has no video stream.
  static MovieProbe read(const std::string& path);
  // Decoded frame `index` (in display order) as 8-bit RGB, row 0 at the bottom like every
  // RgbaImage; throws std::runtime_error as read, or std::out_of_range past the last frame.
  static RgbaImage frame(const std::string& path, int index);
};

}  // namespace cardio
