#pragma once
// A transfer function as a file of its own, in the preset format of data/presets
// (TransferFunction::toJson): what the viewer's editor saves and loads. Loading is strict, since
// the file may come from anywhere: every refusal names the file and what is wrong (not JSON,
// a missing key, a wrong type, HU not strictly increasing, opacity or a colour outside [0, 1],
// a value that is not finite). Saving is atomic: a temporary file beside the target, renamed
// over it, so a crash never leaves half a file.
#include <filesystem>
#include <string>

#include "core/raycast/TransferFunction.h"

namespace cardio {

class TransferFunctionFile {
 public:
  // Throws std::invalid_argument "transfer function file PATH: reason".
  static TransferFunction load(const std::filesystem::path& file);
  // The same checks on text already read (`file` only names it in messages).
  static TransferFunction parse(const std::string& text, const std::filesystem::path& file);
  // Throws std::runtime_error naming the file when it cannot be written.
  static void save(const std::filesystem::path& file, const TransferFunction& tf,
                   const std::string& description = "");
};

}  // namespace cardio
