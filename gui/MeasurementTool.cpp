#include "MeasurementTool.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "MprView.h"
#include "core/Vec3.h"

namespace cardio {
namespace {

constexpr int kLeft = 0, kRight = 1;  // GLFW_MOUSE_BUTTON_LEFT, _RIGHT
constexpr float kHandlePx = 6, kCloseRadiusPx = 8, kMinDragPx = 3;
constexpr unsigned kColour = IM_COL32(255, 210, 0, 255);
constexpr unsigned kSelectedColour = IM_COL32(0, 230, 255, 255);
constexpr unsigned kPendingColour = IM_COL32(120, 255, 120, 255);
constexpr double kPi = 3.14159265358979323846;

float screenDistance(ImVec2 a, ImVec2 b) { return std::hypot(a.x - b.x, a.y - b.y); }

}  // namespace

MeasurementTool::MeasurementTool(MeasurementSet& set, Label label)
    : set_(set), label_(std::move(label)) {}

const char* MeasurementTool::modeName(Mode mode) {
  switch (mode) {
    case Mode::None:
      return "none";
    case Mode::Distance:
      return "distance";
    case Mode::Angle:
      return "angle";
    case Mode::Ellipse:
      return "ellipse";
    case Mode::Polygon:
      return "polygon";
    case Mode::Point:
      return "point";
  }
  return "?";
}

void MeasurementTool::setMode(Mode mode) {
  mode_ = mode;
  pending_.clear();
  dragging_ = grabbing_ = false;
}

bool MeasurementTool::onView(const Measurement& m, const MprView& view) const {
  const double halfSlice = std::max(sliceMm_, view.slabMm()) / 2;
  return distanceFromPlane(m, view.plane().centre(), view.plane().normal()) <= halfSlice;
}

bool MeasurementTool::mouseDown(MprView& view, ImVec2 screen, int button, int) {
  if (!active()) return false;
  if (button == kRight) {  // closes a polygon; otherwise window/level as usual
    if (mode_ != Mode::Polygon || pending_.size() < 3 || pendingView_ != view.name()) return false;
    finish(view, MeasurementKind::Polygon, pending_);
    return true;
  }
  if (button != kLeft) return false;
  if (pending_.empty() && grab(view, screen)) return true;
  const Vec3 world = view.screenToWorld(screen);
  if (mode_ == Mode::Distance || mode_ == Mode::Ellipse) {
    pendingView_ = view.name();
    pending_ = {world};
    cursor_ = world;
    dragging_ = true;
    return true;
  }
  click(view, world, screen);
  return true;
}

void MeasurementTool::mouseMove(MprView& view, ImVec2 screen) {
  if (grabbing_)
    moveGrabbed(view, screen);
  else if (dragging_)
    cursor_ = view.screenToWorld(screen);
}

void MeasurementTool::mouseUp(MprView& view, ImVec2 screen, int button) {
  if (button != kLeft) return;
  if (grabbing_) {
    grabbing_ = false;
    const Measurement* now = set_.find(grab_.id);
    if (!now || *now == grab_.moved) return;
    try {
      set_.update(grab_.moved);
      problem_.clear();
    } catch (const std::invalid_argument& e) {
      problem_ = e.what();
    }
    return;
  }
  if (!dragging_) return;
  dragging_ = false;
  cursor_ = view.screenToWorld(screen);
  // A click without a drag makes nothing (a zero distance or an ellipse without area).
  if (pending_.empty() || screenDistance(view.worldToScreen(pending_[0]), screen) < kMinDragPx) {
    pending_.clear();
    return;
  }
  finish(view, mode_ == Mode::Distance ? MeasurementKind::Distance : MeasurementKind::Ellipse,
         dragShape(view));
}

bool MeasurementTool::grab(const MprView& view, ImVec2 screen) {
  for (const Measurement& m : set_.visibleAt(view.shownPhase())) {
    if (!onView(m, view)) continue;
    for (std::size_t i = 0; i < m.points.size(); ++i)
      if (screenDistance(view.worldToScreen(m.points[i]), screen) < kHandlePx) {
        grab_ = {m.id, i, m};
        grabbing_ = true;
        selected_ = m.id;
        return true;
      }
  }
  return false;
}

void MeasurementTool::moveGrabbed(const MprView& view, ImVec2 screen) {
  const Measurement* original = set_.find(grab_.id);
  if (!original) return;
  // The point keeps its depth along the view's normal, so an ROI stays in its own plane.
  const Vec3 n = view.plane().normal();
  const Vec3 before = original->points[grab_.point];
  Vec3 to = view.screenToWorld(screen);
  to = add(to, scale(n, dot(sub(before, to), n)));
  Measurement moved = *original;
  if (moved.kind == MeasurementKind::Ellipse) {
    const Vec3& c = original->points[0];
    if (grab_.point == 0) {  // the centre carries the ellipse
      const Vec3 shift = sub(to, c);
      for (Vec3& p : moved.points) p = add(p, shift);
    } else {  // an axis end changes that axis's length only, keeping the axes perpendicular
      const Vec3 axis = sub(before, c);
      const double length = std::sqrt(dot(axis, axis));
      const double along = dot(sub(to, c), axis) / length;
      if (std::abs(along) > 1e-6) moved.points[grab_.point] = add(c, scale(axis, along / length));
    }
  } else {
    moved.points[grab_.point] = to;
  }
  grab_.moved = moved;
}

void MeasurementTool::click(MprView& view, const Vec3& world, ImVec2 screen) {
  if (pendingView_ != view.name()) pending_.clear();
  pendingView_ = view.name();
  switch (mode_) {
    case Mode::Angle:
      pending_.push_back(world);
      if (pending_.size() == 3) finish(view, MeasurementKind::Angle, pending_);
      break;
    case Mode::Polygon:
      if (pending_.size() >= 3 &&
          screenDistance(view.worldToScreen(pending_[0]), screen) < kCloseRadiusPx)
        finish(view, MeasurementKind::Polygon, pending_);
      else
        pending_.push_back(world);
      break;
    case Mode::Point:
      finish(view, MeasurementKind::Point, {world});
      break;
    default:
      break;
  }
}

std::vector<Vec3> MeasurementTool::dragShape(const MprView& view) const {
  if (pending_.empty()) return {};
  const Vec3& c = pending_[0];
  if (mode_ == Mode::Distance) return {c, cursor_};
  // The ellipse inscribed in the dragged box: semi-axes along the view's right and up.
  const Vec3 d = sub(cursor_, c);
  const Vec3& r = view.plane().right();
  const Vec3& u = view.plane().up();
  return {c, add(c, scale(r, dot(d, r))), add(c, scale(u, dot(d, u)))};
}

void MeasurementTool::finish(const MprView& view, MeasurementKind kind, std::vector<Vec3> points) {
  Measurement m;
  m.kind = kind;
  m.points = std::move(points);
  if (kind == MeasurementKind::Point) m.text = pointText_;
  if (!allPhases_) m.phase = view.shownPhase();
  m.view = view.name();
  pending_.clear();
  try {
    selected_ = set_.add(m);
    problem_.clear();
  } catch (const std::invalid_argument& e) {
    problem_ = e.what();
  }
}

void MeasurementTool::draw(const MprView& view, ImDrawList* drawList) const {
  for (const Measurement& m : set_.visibleAt(view.shownPhase())) {
    const Measurement& shown = grabbing_ && grab_.id == m.id ? grab_.moved : m;
    if (onView(shown, view))
      drawMeasurement(view, drawList, shown, m.id == selected_ ? kSelectedColour : kColour);
  }
  if (pending_.empty() || pendingView_ != view.name()) return;
  Measurement preview;
  if (dragging_) {
    preview.kind = mode_ == Mode::Distance ? MeasurementKind::Distance : MeasurementKind::Ellipse;
    preview.points = dragShape(view);
  } else {
    // Clicked so far, and a rubber band to the cursor.
    preview.kind = MeasurementKind::Polygon;
    preview.points = pending_;
    const ImVec2 mouse = ImGui::GetIO().MousePos;
    if (view.contains(mouse)) preview.points.push_back(view.screenToWorld(mouse));
    for (std::size_t i = 1; i < preview.points.size(); ++i)
      drawList->AddLine(view.worldToScreen(preview.points[i - 1]),
                        view.worldToScreen(preview.points[i]), kPendingColour, 1.5f);
    return;
  }
  if (preview.kind == MeasurementKind::Ellipse &&
      (preview.points[1] == preview.points[0] || preview.points[2] == preview.points[0]))
    return;
  drawMeasurement(view, drawList, preview, kPendingColour);
}

void MeasurementTool::drawMeasurement(const MprView& view, ImDrawList* drawList,
                                      const Measurement& m, unsigned colour) const {
  std::vector<ImVec2> s;
  for (const Vec3& p : m.points) s.push_back(view.worldToScreen(p));
  switch (m.kind) {
    case MeasurementKind::Distance:
    case MeasurementKind::Angle:
      drawList->AddPolyline(s.data(), static_cast<int>(s.size()), colour, 0, 1.5f);
      break;
    case MeasurementKind::Polygon:
      drawList->AddPolyline(s.data(), static_cast<int>(s.size()), colour, ImDrawFlags_Closed, 1.5f);
      break;
    case MeasurementKind::Ellipse: {
      const Vec3 a = sub(m.points[1], m.points[0]), b = sub(m.points[2], m.points[0]);
      std::vector<ImVec2> outline;
      for (int i = 0; i < 64; ++i) {
        const double t = 2 * kPi * i / 64;
        outline.push_back(view.worldToScreen(
            add(m.points[0], add(scale(a, std::cos(t)), scale(b, std::sin(t))))));
      }
      drawList->AddPolyline(outline.data(), 64, colour, ImDrawFlags_Closed, 1.5f);
      break;
    }
    case MeasurementKind::Point:
      drawList->AddCircleFilled(s[0], 3.5f, colour);
      break;
  }
  for (const ImVec2& p : s) drawList->AddCircle(p, 3.0f, colour);
  std::string text;
  try {
    text = label_(m);
  } catch (const std::invalid_argument&) {
    return;  // a shape in progress that has no value yet
  }
  const ImVec2 at = m.kind == MeasurementKind::Angle ? s[1] : s.back();
  drawList->AddText(ImVec2(at.x + 7, at.y - 16), colour, text.c_str());
}

}  // namespace cardio
