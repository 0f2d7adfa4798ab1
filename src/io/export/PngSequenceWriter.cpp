#include "io/export/PngSequenceWriter.h"

#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "io/export/ImageFile.h"

namespace cardio {

namespace fs = std::filesystem;

PngSequenceWriter::PngSequenceWriter(const std::string& folder, const MovieFormat& format)
    : folder_(folder), width_(format.width), height_(format.height) {
  if (width_ <= 0 || height_ <= 0)
    throw std::invalid_argument("PNG sequence " + folder + ": bad frame size");
  std::error_code error;
  createdFolder_ = fs::create_directories(folder_, error);
  if (error || !fs::is_directory(folder_))
    throw std::runtime_error("cannot create folder " + folder_ + ": " +
                             (error ? error.message() : "not a folder"));
}

PngSequenceWriter::~PngSequenceWriter() {
  if (!finished_) abandon();
}

std::string PngSequenceWriter::frameName(int index) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%05d.png", index);
  return name;
}

std::string PngSequenceWriter::framePath(int index) const {
  return (fs::path(folder_) / frameName(index)).string();
}

void PngSequenceWriter::addFrame(const RgbaImage& frame) {
  if (frame.width() != width_ || frame.height() != height_)
    throw std::invalid_argument("PNG sequence " + folder_ + ": frame of " +
                                std::to_string(frame.width()) + "x" +
                                std::to_string(frame.height()) + ", expected " +
                                std::to_string(width_) + "x" + std::to_string(height_));
  const std::string file = framePath(static_cast<int>(written_.size()));
  writeImage(frame, file);
  written_.push_back(file);
}

void PngSequenceWriter::abandon() {
  std::error_code ignored;
  for (const std::string& file : written_) fs::remove(file, ignored);
  written_.clear();
  if (createdFolder_) fs::remove(folder_, ignored);  // only when empty
  finished_ = true;
}

}  // namespace cardio
