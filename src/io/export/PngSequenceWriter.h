#pragma once
// A movie as a folder of PNG frames, frame_00000.png, frame_00001.png, ... (8-bit RGB through
// io/export/ImageFile). Any size is accepted; the frame rate is the caller's to record.
#include <string>
#include <vector>

#include "io/export/FrameSink.h"

namespace cardio {

class PngSequenceWriter : public FrameSink {
 public:
  // Creates the folder when missing; throws std::runtime_error naming it when it cannot.
  PngSequenceWriter(const std::string& folder, const MovieFormat& format);
  ~PngSequenceWriter() override;

  void addFrame(const RgbaImage& frame) override;
  void finish() override { finished_ = true; }
  // Removes the frames written (the folder stays when it existed before).
  void abandon() override;
  std::string path() const override { return folder_; }

  // frame_NNNNN.png of frame `index`, inside the folder.
  std::string framePath(int index) const;
  static std::string frameName(int index);

 private:
  std::string folder_;
  int width_, height_;
  bool createdFolder_ = false;
  bool finished_ = false;
  std::vector<std::string> written_;
};

}  // namespace cardio
