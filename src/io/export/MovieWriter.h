#pragma once
// An H.264 movie in an MP4 through FFmpeg (libavformat, libavcodec, libswscale): libx264 when
// this libavcodec has it (Debian's does), else the H.264 encoder avcodec_find_encoder gives.
// Constant frame rate (time base 1/fps as a rational), YUV 4:2:0, the quality as libx264's CRF
// (other encoders keep their default rate control). 4:2:0 halves both chroma axes, so the width
// and height must be even: odd sizes are refused, not padded. Errors name the file.
#include <memory>
#include <string>

#include "io/export/FrameSink.h"

namespace cardio {

class MovieWriter : public FrameSink {
 public:
  // Opens `path` and writes the header; throws std::invalid_argument for an odd or non-positive
  // size or a frame rate outside (0, 240], std::runtime_error when there is no H.264 encoder or
  // the file cannot be created.
  MovieWriter(const std::string& path, const MovieFormat& format);
  ~MovieWriter() override;

  // The frame's RGB (clamped to [0, 1], alpha ignored) as the next frame.
  void addFrame(const RgbaImage& frame) override;
  // Drains the encoder's delayed frames and writes the MP4 trailer.
  void finish() override;
  // Closes and deletes the file.
  void abandon() override;
  std::string path() const override { return path_; }

  int framesWritten() const { return frames_; }
  // The encoder in use, e.g. "libx264".
  std::string encoderName() const;

 private:
  struct Codec;
  void open();
  void encode(bool flush);
  [[noreturn]] void fail(const std::string& what, int code) const;

  std::string path_;
  MovieFormat format_;
  std::unique_ptr<Codec> codec_;
  int frames_ = 0;
  bool closed_ = false;
};

}  // namespace cardio
