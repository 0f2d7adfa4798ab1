#include "io/export/FrameSink.h"

#include <filesystem>
#include <stdexcept>

#include "io/export/MovieWriter.h"
#include "io/export/PngSequenceWriter.h"

namespace cardio {

bool isSequenceFolder(const std::string& out) {
  return (!out.empty() && out.back() == '/') || std::filesystem::is_directory(out);
}

std::unique_ptr<FrameSink> openFrameSink(const std::string& out, const MovieFormat& format) {
  if (isSequenceFolder(out)) return std::make_unique<PngSequenceWriter>(out, format);
  if (std::filesystem::path(out).extension() != ".mp4")
    throw std::invalid_argument("cannot export to " + out +
                                ": give a .mp4 file or a folder ending in '/' for PNG frames");
  return std::make_unique<MovieWriter>(out, format);
}

}  // namespace cardio
