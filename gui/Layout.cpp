#include "Layout.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "io/PresetLibrary.h"
#include "render/CardiacScene.h"

namespace cardio {

namespace {

constexpr double kHuPerPixel = 4.0;  // right-drag sensitivity of window and level
constexpr double kPi = 3.14159265358979323846;
constexpr float kStatusHeight = 20;  // the probe's status line under the views

void checkLayout(const std::string& layout) {
  if (layout != "2x2" && layout != "1x3" && layout != "single")
    throw std::invalid_argument("unknown layout '" + layout + "' (known: 2x2, 1x3, single)");
}

double screenAngle(ImVec2 centre, double x, double y) {
  // Screen y runs down; counter-clockwise on screen is positive.
  return std::atan2(-(y - centre.y), x - centre.x);
}

}  // namespace

Layout::Layout(CardiacScene& scene, const std::string& layout)
    : scene_(scene), windowLevel_(PresetLibrary::standard().windowLevel("cardiac-cta")) {
  setLayout(layout);
  // Slicer's colours: axial red, coronal green, sagittal yellow.
  views_.push_back(std::make_unique<MprView>("axial", IM_COL32(235, 70, 70, 255)));
  views_.push_back(std::make_unique<MprView>("coronal", IM_COL32(80, 200, 90, 255)));
  views_.push_back(std::make_unique<MprView>("sagittal", IM_COL32(235, 210, 70, 255)));
  const VolumeGeometry& g = scene.geometry();
  fovCentre_ = g.voxelToWorld(
      {0.5 * (g.dimensions[0] - 1), 0.5 * (g.dimensions[1] - 1), 0.5 * (g.dimensions[2] - 1)});
  const Vec3 extent = g.extent();
  fovMm_ = 1.02 * std::max({extent[0], extent[1], extent[2], 1.0});
  sliceStep_ = std::min({g.spacing[0], g.spacing[1], g.spacing[2]});
  crosshair_.moveTo(fovCentre_);
}

Layout::~Layout() = default;

void Layout::setLayout(const std::string& layout) {
  checkLayout(layout);
  layout_ = layout;
}

MprView* Layout::view(const std::string& name) const {
  for (const auto& v : views_)
    if (v->name() == name) return v.get();
  return nullptr;
}

void Layout::toggleMaximised(const std::string& name) {
  maximised_ = maximised_.empty() ? name : "";
}

LayoutState Layout::state() const {
  LayoutState s;
  s.layout = layout_;
  s.maximised = maximised_;
  s.crosshair = crosshair_.crosshair();
  s.rotation = crosshair_.rotation();
  s.window = windowLevel_.window;
  s.level = windowLevel_.level;
  for (const auto& v : views_)
    s.views.push_back({v->name(), v->slabMm(), slabModeName(v->slabMode()), v->zoom()});
  return s;
}

void Layout::apply(const LayoutState& s) {
  checkLayout(s.layout);
  if (!s.maximised.empty() && s.maximised != "3d" && !view(s.maximised))
    throw std::invalid_argument("unknown view '" + s.maximised + "' to maximise");
  if (!(s.window > 0) || !std::isfinite(s.level))
    throw std::invalid_argument("window must be positive and level finite");
  std::vector<std::pair<MprView*, SlabMode>> modes;
  for (const MprViewState& vs : s.views) {
    MprView* v = view(vs.name);
    if (!v) throw std::invalid_argument("unknown MPR view '" + vs.name + "'");
    if (!(vs.slabMm >= 0)) throw std::invalid_argument("slab of " + vs.name + " is negative");
    modes.emplace_back(v, parseSlabMode(vs.mode));
  }
  LinkedCrosshair checked = crosshair_;
  checked.setRotation(s.rotation);
  crosshair_ = checked;
  crosshair_.moveTo(s.crosshair);
  layout_ = s.layout;
  maximised_ = s.maximised;
  windowLevel_.window = s.window;
  windowLevel_.level = s.level;
  for (std::size_t i = 0; i < modes.size(); ++i) {
    modes[i].first->setSlab(s.views[i].slabMm, modes[i].second);
    modes[i].first->setZoom(s.views[i].zoom);
  }
}

void Layout::arrange(int width, int height) {
  width_ = std::max(width, 1);
  height_ = std::max(height, 1);
  const ImVec2 none(0, 0);
  for (const auto& v : views_) v->setRect(none, none);
  rect3dMin_ = rect3dMax_ = none;
  const std::string whole = wholeWindow3d_        ? "3d"
                            : !maximised_.empty() ? maximised_
                            : layout_ == "single" ? "3d"
                                                  : "";
  // The status line takes a strip at the bottom wherever an MPR view is shown.
  statusLine_ = whole != "3d";
  const float w = static_cast<float>(width_), windowH = static_cast<float>(height_);
  const float h = std::max(1.0f, windowH - (statusLine_ ? kStatusHeight : 0));
  if (whole == "3d") {
    rect3dMax_ = ImVec2(w, h);
  } else if (!whole.empty()) {
    view(whole)->setRect(none, ImVec2(w, h));
  } else if (layout_ == "2x2") {
    const float hw = std::floor(w / 2), hh = std::floor(h / 2);
    views_[0]->setRect(none, ImVec2(hw, hh));
    views_[1]->setRect(ImVec2(hw, 0), ImVec2(w, hh));
    views_[2]->setRect(ImVec2(0, hh), ImVec2(hw, h));
    rect3dMin_ = ImVec2(hw, hh);
    rect3dMax_ = ImVec2(w, h);
  } else {  // 1x3: square MPR views in a column on the left, the 3D view beside them
    const float side = std::floor(std::min(w / 3, h / 3));
    for (int i = 0; i < 3; ++i)
      views_[i]->setRect(ImVec2(0, i * side), ImVec2(side, i == 2 ? h : (i + 1) * side));
    rect3dMin_ = ImVec2(side, 0);
    rect3dMax_ = ImVec2(w, h);
  }
  if (show3d())  // VTK's viewport: normalised, y up
    scene_.renderer()->SetViewport(rect3dMin_.x / w, 1 - rect3dMax_.y / windowH, rect3dMax_.x / w,
                                   1 - rect3dMin_.y / windowH);
}

bool Layout::in3d(double x, double y) const {
  return x >= rect3dMin_.x && x < rect3dMax_.x && y >= rect3dMin_.y && y < rect3dMax_.y;
}

MprView* Layout::viewAt(double x, double y) const {
  for (const auto& v : views_)
    if (v->contains(ImVec2(static_cast<float>(x), static_cast<float>(y)))) return v.get();
  return nullptr;
}

int Layout::update(const CineTime& time) {
  const auto start = std::chrono::steady_clock::now();
  int resliced = 0;
  time_ = time;
  for (const auto& v : views_)
    resliced += v->update(crosshair_, scene_.series(), fovCentre_, fovMm_, time) ? 1 : 0;
  if (resliced && cursorX_ >= 0) updateProbe(cursorX_, cursorY_);
  mprSeconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return resliced;
}

void Layout::draw() {
  const auto start = std::chrono::steady_clock::now();
  ImDrawList* drawList = ImGui::GetBackgroundDrawList();
  for (const auto& v : views_) {
    if (v->rectMax().x <= v->rectMin().x) continue;
    std::vector<const MprView*> others;
    for (const auto& o : views_)
      if (o != v) others.push_back(o.get());
    v->draw(drawList, windowLevel_, crosshair_, others);
    drawList->PushClipRect(v->rectMin(), v->rectMax(), true);
    for (const MprTool* tool : tools_) tool->draw(*v, drawList);
    drawList->PopClipRect();
  }
  drawStatus(drawList);
  mprSeconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ++mprFrames_;
}

bool Layout::doubleClick(int button, double x, double y) {
  if (button != GLFW_MOUSE_BUTTON_LEFT) return false;
  const auto now = std::chrono::steady_clock::now();
  const bool twice = now - lastPress_ < std::chrono::milliseconds(400) &&
                     std::abs(x - lastPressX_) < 5 && std::abs(y - lastPressY_) < 5;
  lastPress_ = twice ? std::chrono::steady_clock::time_point{} : now;
  lastPressX_ = x;
  lastPressY_ = y;
  return twice;
}

bool Layout::onCrosshairLine(const MprView& v, ImVec2 p) const {
  const ImVec2 c = v.worldToScreen(crosshair_.crosshair());
  const float fromCentre = std::hypot(p.x - c.x, p.y - c.y);
  if (fromCentre < 20) return false;
  const Vec3 n = v.plane().normal();
  for (const auto& o : views_) {
    if (o.get() == &v) continue;
    const Vec3 m = o->plane().normal();
    const Vec3 d{n[1] * m[2] - n[2] * m[1], n[2] * m[0] - n[0] * m[2], n[0] * m[1] - n[1] * m[0]};
    const Vec3& x = crosshair_.crosshair();
    const ImVec2 far = v.worldToScreen({x[0] + 100 * d[0], x[1] + 100 * d[1], x[2] + 100 * d[2]});
    const float dx = far.x - c.x, dy = far.y - c.y, len = std::hypot(dx, dy);
    if (len < 1e-3f) continue;
    // Distance from p to the line through c along (dx, dy).
    if (std::abs((p.x - c.x) * dy - (p.y - c.y) * dx) / len < 6) return true;
  }
  return false;
}

bool Layout::mouseDown(int button, int mods, double x, double y) {
  const ImVec2 p(static_cast<float>(x), static_cast<float>(y));
  MprView* v = viewAt(x, y);
  if ((v || in3d(x, y)) && doubleClick(button, x, y)) {
    toggleMaximised(v ? v->name() : "3d");
    return true;
  }
  if (!v) return false;
  dragView_ = v;
  dragX_ = x;
  dragY_ = y;
  for (MprTool* tool : tools_)
    if (tool->active() && tool->mouseDown(*v, p, button, mods)) {
      drag_ = Drag::Tool;
      dragTool_ = tool;
      return true;
    }
  if (button == GLFW_MOUSE_BUTTON_LEFT && onCrosshairLine(*v, p)) {
    drag_ = Drag::Rotate;
    dragAngle_ = screenAngle(v->worldToScreen(crosshair_.crosshair()), x, y);
  } else if (button == GLFW_MOUSE_BUTTON_LEFT) {
    drag_ = Drag::Move;
    crosshair_.moveTo(v->screenToWorld(p));
  } else if (button == GLFW_MOUSE_BUTTON_RIGHT) {
    drag_ = Drag::WindowLevel;
    dragWindow_ = windowLevel_.window;
    dragLevel_ = windowLevel_.level;
  }
  return true;
}

void Layout::mouseUp(int button, double x, double y) {
  if (drag_ == Drag::Tool)
    dragTool_->mouseUp(*dragView_, ImVec2(static_cast<float>(x), static_cast<float>(y)), button);
  drag_ = Drag::None;
}

void Layout::mouseMove(double x, double y) {
  cursorX_ = x;
  cursorY_ = y;
  const ImVec2 p(static_cast<float>(x), static_cast<float>(y));
  switch (drag_) {
    case Drag::Tool:
      dragTool_->mouseMove(*dragView_, p);
      break;
    case Drag::Move:
      crosshair_.moveTo(dragView_->screenToWorld(p));
      break;
    case Drag::Rotate: {
      const double angle = screenAngle(dragView_->worldToScreen(crosshair_.crosshair()), x, y);
      double delta = angle - dragAngle_;
      if (delta > kPi) delta -= 2 * kPi;
      if (delta < -kPi) delta += 2 * kPi;
      crosshair_.rotate(dragView_->name(), delta);
      dragAngle_ = angle;
      break;
    }
    case Drag::WindowLevel:
      // Right: a wider window; up: a higher level (the image darker).
      windowLevel_.window = std::max(1.0, dragWindow_ + kHuPerPixel * (x - dragX_));
      windowLevel_.level = dragLevel_ + kHuPerPixel * (dragY_ - y);
      break;
    case Drag::None:
      break;
  }
  updateProbe(x, y);
}

bool Layout::scroll(double x, double y, double dy, int mods) {
  MprView* v = viewAt(x, y);
  if (!v) return false;
  if (mods & GLFW_MOD_CONTROL)
    v->setZoom(v->zoom() * std::pow(1.1, dy));
  else
    crosshair_.scroll(v->name(), dy * sliceStep_);
  return true;
}

bool Layout::key(int key) {
  if (key == GLFW_KEY_R) {
    crosshair_.reset();
    return true;
  }
  if (key != GLFW_KEY_PAGE_UP && key != GLFW_KEY_PAGE_DOWN) return false;
  MprView* v = viewAt(cursorX_, cursorY_);
  if (!v) v = views_[0].get();
  crosshair_.scroll(v->name(), key == GLFW_KEY_PAGE_UP ? sliceStep_ : -sliceStep_);
  return true;
}

void Layout::updateProbe(double x, double y) {
  const MprView* v = viewAt(x, y);
  if (!v || v->hu().pixelCount() == 0) return;
  const ImVec2 p(static_cast<float>(x), static_cast<float>(y));
  double px = 0, py = 0;
  v->imagePixel(p, px, py);
  const int ix = std::clamp(static_cast<int>(std::lround(px)), 0, v->hu().width() - 1);
  const int iy = std::clamp(static_cast<int>(std::lround(py)), 0, v->hu().height() - 1);
  probe_.valid = true;
  probe_.view = v->name();
  probe_.hu = v->hu().at(ix, iy);
  probe_.inside = v->hu().inside(ix, iy);
  probe_.world = v->screenToWorld(p);
  const Vec3 ijk = scene_.geometry().worldToVoxel(probe_.world);
  for (int a = 0; a < 3; ++a) probe_.voxel[a] = static_cast<int>(std::lround(ijk[a]));
  probe_.phase = v->shownPhase();
}

void Layout::drawStatus(ImDrawList* drawList) const {
  const float top = static_cast<float>(height_) - kStatusHeight;
  const ImVec2 min(0, top), max(static_cast<float>(width_), top + kStatusHeight);
  // A strip of its own under the MPR views; over the 3D view alone, translucent.
  if (statusLine_) drawList->AddRectFilled(min, max, IM_COL32(0, 0, 0, 255));
  if (!probe_.valid) return;
  std::ostringstream text;
  text.precision(1);
  text << std::fixed << probe_.view << ": ";
  if (probe_.inside)
    text << probe_.hu << " HU";
  else
    text << "outside the volume";
  text << " at (" << probe_.world[0] << ", " << probe_.world[1] << ", " << probe_.world[2]
       << ") mm, voxel (" << probe_.voxel[0] << ", " << probe_.voxel[1] << ", " << probe_.voxel[2]
       << "), phase " << probe_.phase + 1 << "/" << scene_.phaseCount() << "   W "
       << std::setprecision(0) << windowLevel_.window << " L " << windowLevel_.level;
  if (!statusLine_) drawList->AddRectFilled(min, max, IM_COL32(0, 0, 0, 170));
  drawList->AddText(ImVec2(6, top + 3), IM_COL32(230, 230, 230, 255), text.str().c_str());
}

}  // namespace cardio
