#include "core/raycast/StereoComposer.h"

#include <algorithm>
#include <stdexcept>

namespace cardio {

namespace {

// Dubois' least-squares red-cyan projection (linear RGB in, linear RGB out), rows r, g, b.
constexpr float kDuboisLeft[3][3] = {
    {0.437f, 0.449f, 0.164f}, {-0.062f, -0.062f, -0.024f}, {-0.048f, -0.050f, -0.017f}};
constexpr float kDuboisRight[3][3] = {
    {-0.011f, -0.032f, -0.007f}, {0.377f, 0.761f, 0.009f}, {-0.026f, -0.093f, 1.234f}};

const std::vector<std::pair<std::string, StereoOutput>>& table() {
  static const std::vector<std::pair<std::string, StereoOutput>> t = {
      {"left", StereoOutput::Left},
      {"right", StereoOutput::Right},
      {"anaglyph", StereoOutput::Anaglyph},
      {"sbs", StereoOutput::SideBySide},
      {"sbs-half", StereoOutput::SideBySideHalf},
      {"interlaced", StereoOutput::Interlaced}};
  return t;
}

void requireSameSize(const RgbaImage& left, const RgbaImage& right) {
  if (left.empty() || !left.sameSize(right))
    throw std::invalid_argument("stereo: the eyes must be non-empty images of one size, got " +
                                std::to_string(left.width()) + "x" + std::to_string(left.height()) +
                                " and " + std::to_string(right.width()) + "x" +
                                std::to_string(right.height()));
}

}  // namespace

StereoOutput StereoComposer::parse(const std::string& text) {
  for (const auto& [name, output] : table())
    if (name == text) return output;
  std::string known;
  for (const auto& n : names()) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown stereo output '" + text + "' (known: " + known + ")");
}

std::string StereoComposer::name(StereoOutput output) {
  for (const auto& [name, o] : table())
    if (o == output) return name;
  return "?";
}

std::vector<std::string> StereoComposer::names() {
  std::vector<std::string> out;
  for (const auto& entry : table()) out.push_back(entry.first);
  return out;
}

void StereoComposer::checkWidth(StereoOutput output, int width) {
  if (output == StereoOutput::SideBySideHalf && width % 2 != 0)
    throw std::invalid_argument("stereo sbs-half needs an even width, got " +
                                std::to_string(width));
}

RgbaImage StereoComposer::compose(StereoOutput output, const RgbaImage& left,
                                  const RgbaImage& right) {
  requireSameSize(left, right);
  switch (output) {
    case StereoOutput::Left:
      return left;
    case StereoOutput::Right:
      return right;
    case StereoOutput::Anaglyph:
      return anaglyph(left, right);
    case StereoOutput::Interlaced:
      return interlaced(left, right);
    case StereoOutput::SideBySideHalf:
      return sideBySideHalf(left, right);
    default:
      return sideBySide(left, right);
  }
}

RgbaImage StereoComposer::anaglyph(const RgbaImage& left, const RgbaImage& right) {
  requireSameSize(left, right);
  RgbaImage out(left.width(), left.height());
  const float* l = left.rgba().data();
  const float* r = right.rgba().data();
  float* o = out.rgba().data();
  for (std::size_t p = 0; p < out.pixelCount(); ++p, l += 4, r += 4, o += 4) {
    for (int c = 0; c < 3; ++c) {
      float v = 0.0f;
      for (int k = 0; k < 3; ++k) v += kDuboisLeft[c][k] * l[k] + kDuboisRight[c][k] * r[k];
      o[c] = std::clamp(v, 0.0f, 1.0f);
    }
    o[3] = std::max(l[3], r[3]);
  }
  return out;
}

RgbaImage StereoComposer::sideBySide(const RgbaImage& left, const RgbaImage& right) {
  requireSameSize(left, right);
  const int w = left.width();
  RgbaImage out(2 * w, left.height());
  for (int y = 0; y < left.height(); ++y) {
    std::copy(left.pixel(0, y), left.pixel(0, y) + 4 * w, out.pixel(0, y));
    std::copy(right.pixel(0, y), right.pixel(0, y) + 4 * w, out.pixel(w, y));
  }
  return out;
}

RgbaImage StereoComposer::sideBySideHalf(const RgbaImage& left, const RgbaImage& right) {
  requireSameSize(left, right);
  checkWidth(StereoOutput::SideBySideHalf, left.width());
  const int half = left.width() / 2;
  RgbaImage out(left.width(), left.height());
  for (int y = 0; y < left.height(); ++y)
    for (int x = 0; x < half; ++x)
      for (int c = 0; c < 4; ++c) {
        out.pixel(x, y)[c] = 0.5f * (left.pixel(2 * x, y)[c] + left.pixel(2 * x + 1, y)[c]);
        out.pixel(half + x, y)[c] =
            0.5f * (right.pixel(2 * x, y)[c] + right.pixel(2 * x + 1, y)[c]);
      }
  return out;
}

RgbaImage StereoComposer::interlaced(const RgbaImage& left, const RgbaImage& right) {
  requireSameSize(left, right);
  const int w = left.width(), h = left.height();
  RgbaImage out(w, h);
  for (int y = 0; y < h; ++y) {
    // Rows are stored bottom-up: the top row is y = h - 1.
    const RgbaImage& eye = (h - 1 - y) % 2 == 0 ? left : right;
    std::copy(eye.pixel(0, y), eye.pixel(0, y) + 4 * w, out.pixel(0, y));
  }
  return out;
}

}  // namespace cardio
