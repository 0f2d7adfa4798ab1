// The VOI box widget's maths: projection, handle picking, face and box drags against closed
// forms (an orthographic view down -z at 100 pixels per mm) and, in perspective, against the
// projection itself: the dragged handle lands where the cursor says.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "core/raycast/VoiBox.h"

using namespace cardio;

namespace {

// World -> NDC: x and y as they are (view down -z), z scaled into [-1, 1]; 200 x 200 pixels.
ScreenProjection orthographic() {
  return ScreenProjection({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, -0.1, 0, 0, 0, 0, 1}, 0, 0, 200, 200);
}

// A perspective camera at (1, 2, 6) looking at the origin, 30 degree vertical view angle, on a
// 300 x 200 viewport at (10, 20), as vtkCamera's composite projection (row-major).
ScreenProjection perspective() {
  const Vec3 eye{1, 2, 6};
  Vec3 f{-eye[0], -eye[1], -eye[2]};
  const double fl = std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
  for (double& v : f) v /= fl;
  const Vec3 up{0, 1, 0};
  Vec3 r{f[1] * up[2] - f[2] * up[1], f[2] * up[0] - f[0] * up[2], f[0] * up[1] - f[1] * up[0]};
  const double rl = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
  for (double& v : r) v /= rl;
  const Vec3 u{r[1] * f[2] - r[2] * f[1], r[2] * f[0] - r[0] * f[2], r[0] * f[1] - r[1] * f[0]};
  const auto dot = [](const Vec3& a, const Vec3& b) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  };
  const std::array<double, 16> view{
      r[0],  r[1],  r[2],  -dot(r, eye), u[0], u[1], u[2], -dot(u, eye),
      -f[0], -f[1], -f[2], dot(f, eye),  0,    0,    0,    1};
  const double t = 1 / std::tan(15 * 3.14159265358979 / 180), aspect = 1.5, n = 1, fa = 20;
  const std::array<double, 16> proj{
      t / aspect, 0, 0,  0, 0, t, 0, 0, 0, 0, -(fa + n) / (fa - n), -2 * fa * n / (fa - n),
      0,          0, -1, 0};
  std::array<double, 16> m{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 4; ++k) m[4 * i + j] += proj[4 * i + k] * view[4 * k + j];
  return ScreenProjection(m, 10, 20, 300, 200);
}

VoiBox unitBox() {
  return VoiBox({-0.5, -0.5, -0.5}, {0.5, 0.5, 0.5}, {-1, -1, -1}, {1, 1, 1}, 0.1);
}

}  // namespace

TEST(ScreenProjection, MapsNdcToTheViewportWithYDown) {
  const ScreenProjection p = orthographic();
  const auto centre = p.project({0, 0, 0});
  ASSERT_TRUE(centre);
  EXPECT_NEAR(centre->x, 100, 1e-12);
  EXPECT_NEAR(centre->y, 100, 1e-12);
  const auto corner = p.project({1, 1, 0});
  EXPECT_NEAR(corner->x, 200, 1e-12);
  EXPECT_NEAR(corner->y, 0, 1e-12) << "world up is screen up: smaller y";
  EXPECT_FALSE(perspective().project({2, 4, 12})) << "behind the eye";
}

TEST(VoiBox, HandlesEdgesAndFraction) {
  const VoiBox b = unitBox();
  EXPECT_NEAR(b.fraction(), 1.0 / 8, 1e-12);
  EXPECT_EQ(b.handle(1), (Vec3{0.5, 0, 0}));
  EXPECT_EQ(b.handle(2), (Vec3{0, -0.5, 0}));
  EXPECT_EQ(b.handle(VoiBox::kCentre), (Vec3{0, 0, 0}));
  double length = 0;
  for (const auto& e : b.edges())
    length += std::sqrt(std::pow(e[1][0] - e[0][0], 2) + std::pow(e[1][1] - e[0][1], 2) +
                        std::pow(e[1][2] - e[0][2], 2));
  EXPECT_NEAR(length, 12.0, 1e-12) << "12 unit edges";
}

TEST(VoiBox, PicksTheNearestHandleAndSkipsFacesSeenEdgeOn) {
  const VoiBox b = unitBox();
  const ScreenProjection p = orthographic();
  EXPECT_EQ(b.pick(p, {152, 101}, 8), 1) << "+x face handle at (150, 100)";
  EXPECT_EQ(b.pick(p, {100, 48}, 8), 3) << "+y face handle at (100, 50)";
  EXPECT_EQ(b.pick(p, {101, 99}, 8), VoiBox::kCentre) << "the z faces are edge-on here";
  EXPECT_EQ(b.pick(p, {130, 130}, 8), -1);
}

TEST(VoiBox, FaceMovesAlongItsNormalByTheDragsShareOnItsScreenDirection) {
  const ScreenProjection p = orthographic();
  VoiBox b = unitBox();
  EXPECT_NEAR(b.dragFace(1, {20, 35}, p), 0.2, 1e-9) << "100 px per mm; the y part is across";
  EXPECT_NEAR(b.high()[0], 0.7, 1e-9);
  EXPECT_NEAR(b.dragFace(2, {0, 30}, p), -0.3, 1e-9) << "-y face dragged down: outwards";
  EXPECT_NEAR(b.low()[1], -0.8, 1e-9);
  EXPECT_EQ(b.dragFace(5, {40, 40}, p), 0.0) << "edge-on";
  // Clamped to the volume and to the minimum size.
  b.dragFace(1, {500, 0}, p);
  EXPECT_NEAR(b.high()[0], 1.0, 1e-12);
  b.dragFace(1, {-500, 0}, p);
  EXPECT_NEAR(b.high()[0], b.low()[0] + 0.1, 1e-12);
  EXPECT_THROW(b.dragFace(6, {1, 1}, p), std::invalid_argument);
}

TEST(VoiBox, FaceHandleFollowsTheCursorInPerspective) {
  const ScreenProjection p = perspective();
  for (int face = 0; face < 6; ++face) {
    VoiBox b = unitBox();
    const auto before = p.project(b.handle(face));
    // The axis's screen direction at the handle.
    Vec3 probe = b.handle(face);
    probe[face / 2] += 1e-4;
    const auto ahead = p.project(probe);
    double dx = ahead->x - before->x, dy = ahead->y - before->y;
    const double l = std::hypot(dx, dy);
    dx /= l, dy /= l;
    const ScreenPoint delta{12 * dx - 5 * dy, 12 * dy + 5 * dx};  // 12 px along, 5 across
    const double moved = b.dragFace(face, delta, p);
    EXPECT_GT(moved, 0) << face;
    const auto after = p.project(b.handle(face));
    EXPECT_NEAR((after->x - before->x) * dx + (after->y - before->y) * dy, 12.0, 1e-6) << face;
  }
}

TEST(VoiBox, BoxMovesInTheScreenPlaneAndStaysInsideTheVolume) {
  VoiBox b = unitBox();
  const Vec3 moved = b.dragBox({30, -20}, orthographic());
  EXPECT_NEAR(moved[0], 0.3, 1e-9);
  EXPECT_NEAR(moved[1], 0.2, 1e-9);
  EXPECT_NEAR(moved[2], 0.0, 1e-9);
  EXPECT_NEAR(b.high()[0] - b.low()[0], 1.0, 1e-12) << "size kept";
  b.dragBox({1000, 0}, orthographic());
  EXPECT_NEAR(b.high()[0], 1.0, 1e-12);
  EXPECT_NEAR(b.low()[0], 0.0, 1e-12);

  const ScreenProjection p = perspective();
  VoiBox c = unitBox();
  const auto before = p.project(c.handle(VoiBox::kCentre));
  c.dragBox({15, -10}, p);
  const auto after = p.project(c.handle(VoiBox::kCentre));
  EXPECT_NEAR(after->x - before->x, 15, 1e-6);
  EXPECT_NEAR(after->y - before->y, -10, 1e-6);
}

TEST(VoiBox, ScalesAboutItsCentreAndRefusesBadBoxes) {
  VoiBox b = unitBox();
  b.moveCentreTo({0.2, 0, 0});
  b.scaleTo(1.0 / 64);
  EXPECT_NEAR(b.fraction(), 1.0 / 64, 1e-12);
  EXPECT_NEAR(b.handle(VoiBox::kCentre)[0], 0.2, 1e-12);
  b.scaleTo(1.0);
  EXPECT_NEAR(b.fraction(), 1.0, 1e-12) << "the whole volume, centre moved inside";
  EXPECT_THROW(b.scaleTo(0), std::invalid_argument);
  EXPECT_THROW(VoiBox({-2, 0, 0}, {0.5, 0.5, 0.5}, {-1, -1, -1}, {1, 1, 1}, 0.1),
               std::invalid_argument);
  EXPECT_THROW(VoiBox({0, 0, 0}, {0.05, 0.5, 0.5}, {-1, -1, -1}, {1, 1, 1}, 0.1),
               std::invalid_argument);
  EXPECT_THROW(VoiBox({0, 0, 0}, {0.5, 0.5, 0.5}, {-1, -1, -1}, {1, 1, 1}, 0),
               std::invalid_argument);
}
