#include "MprView.h"

#include <GL/gl.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "core/Vec3.h"
#include "core/mpr/OrientationLabels.h"
#include "core/mpr/Reslicer.h"

namespace cardio {

namespace {

std::string planeKey(const ReslicePlane& p) {
  std::ostringstream key;
  key << std::setprecision(12);
  for (const Vec3* v : {&p.centre(), &p.right(), &p.up()})
    for (double c : *v) key << c << ',';
  key << p.spacingX() << ',' << p.width() << 'x' << p.height();
  return key.str();
}

// The longest "nice" length (1, 2 or 5 times a power of ten) of at most `mm`.
double niceLength(double mm) {
  const double decade = std::pow(10.0, std::floor(std::log10(mm)));
  for (double m : {5.0, 2.0, 1.0})
    if (m * decade <= mm) return m * decade;
  return decade;
}

constexpr ImU32 kLabel = IM_COL32(255, 220, 120, 255);
constexpr ImU32 kShadow = IM_COL32(0, 0, 0, 200);

void shadowedText(ImDrawList* drawList, ImVec2 at, ImU32 colour, const std::string& text) {
  drawList->AddText(ImVec2(at.x + 1, at.y + 1), kShadow, text.c_str());
  drawList->AddText(at, colour, text.c_str());
}

}  // namespace

MprView::MprView(std::string name, ImU32 colour, int maxSide)
    : name_(std::move(name)),
      colour_(colour),
      maxSide_(maxSide),
      plane_(ReslicePlane::named(name_, {0, 0, 0}, 1.0, 1, 1)) {}

MprView::~MprView() { releaseTexture(); }

void MprView::releaseTexture() {
  if (texture_) glDeleteTextures(1, &texture_);
  texture_ = 0;
  textureStale_ = true;
}

void MprView::setSlab(double mm, SlabMode mode) {
  if (!(mm >= 0) || !std::isfinite(mm))
    throw std::invalid_argument("slab thickness must be a non-negative number of mm");
  slabMm_ = mm;
  mode_ = mode;
}

void MprView::setZoom(double zoom) {
  if (std::isfinite(zoom)) zoom_ = std::clamp(zoom, 0.25, 16.0);
}

bool MprView::contains(ImVec2 s) const {
  return s.x >= min_.x && s.x < max_.x && s.y >= min_.y && s.y < max_.y;
}

void MprView::imagePixel(ImVec2 s, double& x, double& y) const {
  x = (s.x - min_.x) / (max_.x - min_.x) * plane_.width() - 0.5;
  y = (max_.y - s.y) / (max_.y - min_.y) * plane_.height() - 0.5;
}

Vec3 MprView::screenToWorld(ImVec2 s) const {
  double x = 0, y = 0;
  imagePixel(s, x, y);
  return plane_.pixelCentre(x, y);
}

ImVec2 MprView::worldToScreen(const Vec3& w) const {
  const Vec3 d{w[0] - plane_.centre()[0], w[1] - plane_.centre()[1], w[2] - plane_.centre()[2]};
  const double x = dot(d, plane_.right()) / plane_.spacingX() + 0.5 * (plane_.width() - 1);
  const double y = dot(d, plane_.up()) / plane_.spacingY() + 0.5 * (plane_.height() - 1);
  return ImVec2(static_cast<float>(min_.x + (x + 0.5) / plane_.width() * (max_.x - min_.x)),
                static_cast<float>(max_.y - (y + 0.5) / plane_.height() * (max_.y - min_.y)));
}

double MprView::pixelsPerMm() const {
  return (max_.x - min_.x) / (plane_.width() * plane_.spacingX());
}

bool MprView::update(const LinkedCrosshair& crosshair, const PhaseSeries& series,
                     const Vec3& fovCentre, double fovMm, const CineTime& time) {
  const double rw = max_.x - min_.x, rh = max_.y - min_.y;
  if (rw < 2 || rh < 2) {  // hidden: the plane follows the crosshair (its lines, its outline)
    plane_ = crosshair.plane(name_, fovCentre, plane_.spacingX(), plane_.width(), plane_.height());
    return false;
  }
  // At most maxSide_ image pixels along the longer side, stretched over the rectangle.
  const double f = std::min(1.0, maxSide_ / std::max(rw, rh));
  const int iw = std::max(1, static_cast<int>(std::lround(rw * f)));
  const int ih = std::max(1, static_cast<int>(std::lround(rh * f)));
  const double spacing = fovMm / zoom_ / std::min(rw, rh) * rw / iw;
  const ReslicePlane plane = crosshair.plane(name_, fovCentre, spacing, iw, ih);
  const bool slab = mode_ != SlabMode::Thin && slabMm_ > 0;
  std::ostringstream key;
  key << planeKey(plane) << '|' << (slab ? slabModeName(mode_) : "thin") << slabMm_ << '|';
  std::size_t phase = time.phase;
  if (time.interpolate) {
    const PhaseSeries::Bracket b = series.bracket(time.fraction);
    phase = b.weight < 0.5 ? b.first : b.second;
    key << std::setprecision(12) << b.first << ',' << b.second << ',' << b.weight;
  } else {
    key << "phase " << phase;
  }
  plane_ = plane;
  if (key.str() == key_) return false;
  Reslicer::Options options;
  options.mode = slab ? mode_ : SlabMode::Thin;
  options.slabMm = slab ? slabMm_ : 0.0;
  const Reslicer reslicer(options);
  const auto start = std::chrono::steady_clock::now();
  hu_ = time.interpolate ? reslicer.reslice(series, time.fraction, plane)
                         : reslicer.reslice(series.phase(phase).volume, plane);
  lastResliceMs_ =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  shownPhase_ = phase;
  key_ = key.str();
  textureStale_ = true;
  return true;
}

void MprView::upload(const WindowLevel& wl) {
  std::vector<std::uint8_t> rgba(4 * hu_.pixelCount());
  const double lower = wl.lowerHu(), scale = 255.0 / wl.window;
  const float* hu = hu_.data();
  const std::uint8_t* inside = hu_.insideMask();
  for (std::size_t p = 0; p < hu_.pixelCount(); ++p) {
    const std::uint8_t g =
        inside[p] ? static_cast<std::uint8_t>(std::clamp((hu[p] - lower) * scale, 0.0, 255.0)) : 0;
    rgba[4 * p] = rgba[4 * p + 1] = rgba[4 * p + 2] = g;
    rgba[4 * p + 3] = 255;
  }
  // VTK and ImGui keep their own GL state: put back what this changes.
  GLint bound = 0, alignment = 4;
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &bound);
  glGetIntegerv(GL_UNPACK_ALIGNMENT, &alignment);
  if (!texture_) glGenTextures(1, &texture_);
  glBindTexture(GL_TEXTURE_2D, texture_);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, hu_.width(), hu_.height(), 0, GL_RGBA, GL_UNSIGNED_BYTE,
               rgba.data());
  glPixelStorei(GL_UNPACK_ALIGNMENT, alignment);
  glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(bound));
  uploaded_ = wl;
  textureStale_ = false;
}

void MprView::draw(ImDrawList* drawList, const WindowLevel& wl, const LinkedCrosshair& crosshair,
                   const std::vector<const MprView*>& others) {
  drawList->AddRectFilled(min_, max_, IM_COL32(0, 0, 0, 255));
  if (hu_.pixelCount() == 0) return;
  if (textureStale_ || wl.window != uploaded_.window || wl.level != uploaded_.level) upload(wl);
  // Texture row 0 is the image's bottom row: v runs bottom to top.
  drawList->AddImage(reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(texture_)), min_,
                     max_, ImVec2(0, 1), ImVec2(1, 0));
  drawList->PushClipRect(min_, max_, true);
  drawOverlay(drawList, crosshair, others);
  drawList->PopClipRect();
}

void MprView::drawOverlay(ImDrawList* drawList, const LinkedCrosshair& crosshair,
                          const std::vector<const MprView*>& others) const {
  // The other planes cut this one along n x n_other, through the crosshair; a gap around the
  // crosshair keeps the anatomy there visible.
  const Vec3& c = crosshair.crosshair();
  const ImVec2 centre = worldToScreen(c);
  const float reach = 2 * ((max_.x - min_.x) + (max_.y - min_.y)), gap = 12;
  const Vec3 n = plane_.normal();
  for (const MprView* other : others) {
    const Vec3 d = cross(n, other->plane().normal());
    const ImVec2 far = worldToScreen({c[0] + 100 * d[0], c[1] + 100 * d[1], c[2] + 100 * d[2]});
    const float dx = far.x - centre.x, dy = far.y - centre.y, len = std::hypot(dx, dy);
    if (len < 1e-3f) continue;
    const float ux = dx / len, uy = dy / len;
    for (float sign : {1.0f, -1.0f})
      drawList->AddLine(ImVec2(centre.x + sign * gap * ux, centre.y + sign * gap * uy),
                        ImVec2(centre.x + sign * reach * ux, centre.y + sign * reach * uy),
                        other->colour(), 1.5f);
  }
  const OrientationLabels labels = OrientationLabels::of(plane_);
  const float midX = 0.5f * (min_.x + max_.x), midY = 0.5f * (min_.y + max_.y), pad = 6;
  const auto width = [](const std::string& t) { return ImGui::CalcTextSize(t.c_str()).x; };
  const float lineH = ImGui::GetTextLineHeight();
  shadowedText(drawList, ImVec2(min_.x + pad, midY - lineH / 2), kLabel, labels.left);
  shadowedText(drawList, ImVec2(max_.x - pad - width(labels.right), midY - lineH / 2), kLabel,
               labels.right);
  shadowedText(drawList, ImVec2(midX - width(labels.top) / 2, min_.y + pad), kLabel, labels.top);
  shadowedText(drawList, ImVec2(midX - width(labels.bottom) / 2, max_.y - pad - lineH), kLabel,
               labels.bottom);
  std::string title = name_;
  if (mode_ != SlabMode::Thin && slabMm_ > 0) {
    std::ostringstream slab;
    slab << "  " << slabModeName(mode_) << " " << std::setprecision(3) << slabMm_ << " mm";
    title += slab.str();
  }
  shadowedText(drawList, ImVec2(min_.x + pad, min_.y + pad), colour_, title);
  drawScaleBar(drawList);
  drawList->AddRect(min_, max_, colour_, 0, 0, 1.0f);
}

void MprView::drawScaleBar(ImDrawList* drawList) const {
  const double ppm = pixelsPerMm();
  if (!(ppm > 0)) return;
  const double mm = niceLength(0.25 * (max_.x - min_.x) / ppm);
  const float length = static_cast<float>(mm * ppm), pad = 10;
  const float lineH = ImGui::GetTextLineHeight();
  const float x1 = max_.x - pad, x0 = x1 - length, y = max_.y - pad - lineH - 4;
  const ImU32 white = IM_COL32(255, 255, 255, 230);
  drawList->AddLine(ImVec2(x0, y), ImVec2(x1, y), white, 2);
  drawList->AddLine(ImVec2(x0, y - 4), ImVec2(x0, y + 4), white, 2);
  drawList->AddLine(ImVec2(x1, y - 4), ImVec2(x1, y + 4), white, 2);
  std::ostringstream text;
  text << mm << " mm";
  const float w = ImGui::CalcTextSize(text.str().c_str()).x;
  shadowedText(drawList, ImVec2(x1 - w, y + 4), white, text.str());
}

}  // namespace cardio
