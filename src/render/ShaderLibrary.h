#pragma once
// The tiny include step that joins the small GLSL files in shaders/ (embedded at build time):
// a line `#include "name.glsl"` is replaced by that file's text, once per program, recursively.
#include <string>

namespace cardio {

class ShaderLibrary {
 public:
  // Full source of `name` with its includes resolved; throws std::runtime_error naming the
  // missing file or an include cycle.
  static std::string compose(const std::string& name);
  static bool has(const std::string& name);
};

}  // namespace cardio
