#pragma once
// The stereo outputs made from a left and a right eye image (linear RGB, row 0 at the bottom as
// RgbaImage keeps it), for the display each user has:
// - anaglyph: red-cyan glasses, a quick look anywhere. Least-squares colour (E. Dubois, "A
//   projection method to generate anaglyph stereo images", ICASSP 2001, and his red-cyan
//   matrices), applied to linear RGB as the method requires, clamped to [0, 1];
// - sbs / sbs-half: side by side, left eye on the left (3D monitors, HMD mirrors); sbs is twice
//   as wide as an eye, sbs-half squeezes each eye to half its width (pairs of columns averaged;
//   the monitor stretches them back), so it is as wide as one eye;
// - interlaced: row-interlaced for passive polarised monitors, the top row (and every second
//   row below it) from the left eye, the others from the right;
// - left / right: one eye alone.
#include <string>
#include <vector>

#include "core/raycast/RgbaImage.h"

namespace cardio {

enum class StereoOutput { Left, Right, Anaglyph, SideBySide, SideBySideHalf, Interlaced };

class StereoComposer {
 public:
  // "left", "right", "anaglyph", "sbs", "sbs-half", "interlaced"; throws std::invalid_argument
  // naming the text and the known names.
  static StereoOutput parse(const std::string& name);
  static std::string name(StereoOutput output);
  static std::vector<std::string> names();

  // Throws std::invalid_argument when eyes `width` wide cannot make `output` (sbs-half needs an
  // even width).
  static void checkWidth(StereoOutput output, int width);

  // Throws std::invalid_argument when the eyes differ in size.
  static RgbaImage compose(StereoOutput output, const RgbaImage& left, const RgbaImage& right);
  static RgbaImage anaglyph(const RgbaImage& left, const RgbaImage& right);
  static RgbaImage sideBySide(const RgbaImage& left, const RgbaImage& right);
  static RgbaImage sideBySideHalf(const RgbaImage& left, const RgbaImage& right);
  static RgbaImage interlaced(const RgbaImage& left, const RgbaImage& right);
};

}  // namespace cardio
