#pragma once
// Where an exported movie's frames go, one after the other: an MP4 (MovieWriter) or a folder of
// PNGs (PngSequenceWriter). A sink that is neither finished nor abandoned when destroyed is
// abandoned: a cancelled or failed export leaves no partial output behind.
#include <memory>
#include <string>

#include "core/raycast/RgbaImage.h"

namespace cardio {

class FrameSink {
 public:
  virtual ~FrameSink() = default;
  // Appends one frame of the sink's size; throws std::invalid_argument for another size,
  // std::runtime_error naming the file for an encoding or write failure.
  virtual void addFrame(const RgbaImage& frame) = 0;
  // Completes the output (flushes the encoder, writes the trailer).
  virtual void finish() = 0;
  // Removes what was written so far.
  virtual void abandon() = 0;
  // The file or folder written.
  virtual std::string path() const = 0;
};

struct MovieFormat {
  int width = 0, height = 0;
  double fps = 25.0;
  int crf = 20;  // H.264 quality (libx264's constant rate factor: 0 lossless .. 51 worst)
};

// True when `out` names a folder: it ends in '/' or is an existing directory.
bool isSequenceFolder(const std::string& out);
// A PngSequenceWriter for a folder (see isSequenceFolder), else a MovieWriter, which needs a
// .mp4 name. Throws std::invalid_argument naming `out` for another extension or a bad format.
std::unique_ptr<FrameSink> openFrameSink(const std::string& out, const MovieFormat& format);

}  // namespace cardio
