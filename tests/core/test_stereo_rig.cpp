#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "core/raycast/StereoRig.h"

using namespace cardio;

namespace {

using Matrix4 = StereoRig::Matrix4;

// A mono camera at world (10, -500, 20) looking along +y (world) with +z up: eye x = world x,
// eye y = world z, eye z = -(world y + 500) + ... (the camera looks down -z in eye space).
MonoCamera monoCamera(double zeta = 0.75) {
  MonoCamera m;
  // Rows: eye x = (1, 0, 0), eye y = (0, 0, 1), eye z = (0, -1, 0); eye = R (world - position).
  const double px = 10, py = -500, pz = 20;
  m.view = {1, 0, 0, -px, 0, 0, 1, -pz, 0, -1, 0, py, 0, 0, 0, 1};
  m.nearDistance = 100;
  m.farDistance = 400;
  m.viewAngleDeg = 30;
  m.zeta = zeta;
  return m;
}

std::array<double, 4> times(const Matrix4& m, const std::array<double, 4>& v) {
  std::array<double, 4> out{};
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) out[r] += m[4 * r + c] * v[c];
  return out;
}

// NDC (x, y) of world point p through eye `eye`'s projection * view.
std::array<double, 2> ndc(const StereoRig& rig, StereoEye eye, const std::array<double, 3>& p) {
  const auto e = times(rig.view(eye), {p[0], p[1], p[2], 1});
  const auto c = times(rig.projection(eye), e);
  return {c[0] / c[3], c[1] / c[3]};
}

// World point at eye-space distance `distance` on the mono axis, offset (x, y) in eye space.
std::array<double, 3> worldAt(double x, double y, double distance) {
  return {10 + x, -500 + distance, 20 + y};
}

}  // namespace

TEST(StereoRig, PaperPresetReproducesSection35) {
  const StereoRig rig = StereoRig::paper(monoCamera(0.75));
  // l_n = 100, l_f = 400: d = 100 + 2 * 300 / 3 = 300; tan(22.5 deg) = sqrt(2) - 1.
  const double t = std::sqrt(2.0) - 1.0;
  EXPECT_NEAR(rig.focalDistance(), 300.0, 1e-12);
  EXPECT_NEAR(rig.xTilde(), 300.0 * t, 1e-12);
  EXPECT_NEAR(rig.yTilde(), 300.0 * t * 0.75, 1e-12);
  const double cx = 300.0 * t * 100.0 / 300.0;  // 41.42...
  EXPECT_NEAR(rig.cx(), cx, 1e-12);
  EXPECT_NEAR(rig.cy(), cx * 0.75, 1e-12);
  EXPECT_NEAR(rig.gamma(), 0.2 * cx, 1e-12);
  EXPECT_NEAR(rig.sceneShift(StereoEye::Left), cx, 1e-12);    // glTranslated(c_x, 0, 0)
  EXPECT_NEAR(rig.sceneShift(StereoEye::Right), -cx, 1e-12);  // glTranslated(-c_x, 0, 0)
  const Frustum l = rig.frustum(StereoEye::Left), r = rig.frustum(StereoEye::Right);
  EXPECT_NEAR(l.left, -cx + 0.2 * cx, 1e-12);  // eps = +gamma for the left eye
  EXPECT_NEAR(l.right, cx + 0.2 * cx, 1e-12);
  EXPECT_NEAR(r.left, -cx - 0.2 * cx, 1e-12);  // eps = -gamma for the right eye
  EXPECT_NEAR(r.right, cx - 0.2 * cx, 1e-12);
  for (const Frustum& f : {l, r}) {
    EXPECT_NEAR(f.top, cx * 0.75, 1e-12);
    EXPECT_NEAR(f.bottom, -cx * 0.75, 1e-12);
    EXPECT_EQ(f.nearDistance, 100.0);
    EXPECT_EQ(f.farDistance, 400.0);
  }
  // glFrustum's matrix for the left eye, by hand.
  const Matrix4 p = rig.projection(StereoEye::Left);
  EXPECT_NEAR(p[0], 200.0 / (2 * cx), 1e-12);
  EXPECT_NEAR(p[2], (2 * 0.2 * cx) / (2 * cx), 1e-12);  // (r + l) / (r - l) = 0.2
  EXPECT_NEAR(p[5], 200.0 / (1.5 * cx), 1e-12);
  EXPECT_NEAR(p[6], 0.0, 1e-12);
  EXPECT_NEAR(p[10], -500.0 / 300.0, 1e-12);
  EXPECT_NEAR(p[11], -80000.0 / 300.0, 1e-12);
  EXPECT_EQ(p[14], -1.0);
  EXPECT_EQ(p[15], 0.0);
  // The numbers imply the plane of zero parallax: l_n c_x / gamma = 5 l_n.
  EXPECT_NEAR(rig.zeroParallaxDistance(), 500.0, 1e-9);
}

TEST(StereoRig, ViewsAreTheMonoViewTranslatedSideways) {
  const MonoCamera mono = monoCamera();
  const StereoRig rig = StereoRig::paper(mono);
  for (StereoEye eye : {StereoEye::Left, StereoEye::Right}) {
    const Matrix4 v = rig.view(eye);
    Matrix4 expected = mono.view;
    expected[3] += rig.sceneShift(eye);
    for (int i = 0; i < 16; ++i) EXPECT_NEAR(v[i], expected[i], 1e-12) << i;
  }
}

TEST(StereoRig, NoVerticalParallaxForAnyPointInEitherPreset) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> side(-80, 80), depth(120, 390);
  PhysicalStereo physical;
  physical.eyeSeparationMm = 65;
  physical.focalMm = 250;
  for (const StereoRig& rig :
       {StereoRig::paper(monoCamera()), StereoRig::physical(monoCamera(), physical, 300)}) {
    for (int i = 0; i < 200; ++i) {
      const auto p = worldAt(side(rng), side(rng), depth(rng));
      const auto l = ndc(rig, StereoEye::Left, p), r = ndc(rig, StereoEye::Right, p);
      // Identical NDC y: the same image row at any resolution.
      EXPECT_NEAR(l[1], r[1], 1e-12);
      const int rowL = static_cast<int>(std::floor((l[1] + 1) / 2 * 1024));
      const int rowR = static_cast<int>(std::floor((r[1] + 1) / 2 * 1024));
      EXPECT_EQ(rowL, rowR);
    }
  }
}

TEST(StereoRig, PhysicalPresetHasZeroDisparityAtTheFocalPlaneAndSignedParallaxElsewhere) {
  PhysicalStereo physical;
  physical.eyeSeparationMm = 65;
  physical.focalMm = 250;
  const StereoRig rig = StereoRig::physical(monoCamera(), physical, 300);
  EXPECT_NEAR(rig.zeroParallaxDistance(), 250.0, 1e-9);
  for (double x : {-60.0, 0.0, 35.0}) {
    const auto at = [&](double distance) {
      const auto p = worldAt(x, 12, distance);
      return ndc(rig, StereoEye::Right, p)[0] - ndc(rig, StereoEye::Left, p)[0];
    };
    EXPECT_NEAR(at(250), 0.0, 1e-12);
    EXPECT_LT(at(150), -0.05);  // in front of the screen: crossed (negative) parallax
    EXPECT_GT(at(380), 0.02);   // behind: positive
    EXPECT_NEAR(at(150), rig.disparityNdc(150), 1e-12);
    EXPECT_NEAR(at(380), rig.disparityNdc(380), 1e-12);
  }
  // Eyes at -/+ e/2: the scene moves the other way.
  EXPECT_NEAR(rig.sceneShift(StereoEye::Left), 32.5, 1e-12);
  // The vertical aperture is the mono camera's: top = l_n tan(15 deg).
  EXPECT_NEAR(rig.frustum(StereoEye::Left).top, 100 * std::tan(15 * M_PI / 180), 1e-12);
  // No focal distance given: the mono camera's.
  EXPECT_NEAR(StereoRig::physical(monoCamera(), {65, 0}, 300).zeroParallaxDistance(), 300, 1e-9);
}

TEST(StereoRig, PaperPresetParallaxChangesSignAtFiveNearDistances) {
  const StereoRig rig = StereoRig::paper(monoCamera());
  const auto disparity = [&](double distance) {
    const auto p = worldAt(5, -7, distance);
    return ndc(rig, StereoEye::Right, p)[0] - ndc(rig, StereoEye::Left, p)[0];
  };
  EXPECT_NEAR(disparity(500), 0.0, 1e-12);
  EXPECT_LT(disparity(300), 0.0);
  EXPECT_GT(disparity(800), 0.0);
  // 2 (0.2 - l_n / z) at z = l_n: -1.6 NDC.
  EXPECT_NEAR(disparity(100), -1.6, 1e-12);
}

TEST(StereoRig, RefusesBadInput) {
  MonoCamera bad = monoCamera();
  bad.farDistance = 50;
  EXPECT_THROW(StereoRig::paper(bad), std::invalid_argument);
  bad = monoCamera();
  bad.zeta = 0;
  EXPECT_THROW(StereoRig::paper(bad), std::invalid_argument);
  EXPECT_THROW(StereoRig::physical(monoCamera(), {0, 250}, 300), std::invalid_argument);
  EXPECT_THROW(StereoRig::physical(monoCamera(), {65, 0}, 0), std::invalid_argument);
  EXPECT_THROW(StereoRig::paper(monoCamera()).disparityNdc(0), std::invalid_argument);
  EXPECT_EQ(parseStereoPreset("physical"), StereoPreset::Physical);
  try {
    parseStereoPreset("toe-in");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'toe-in'"), std::string::npos);
  }
}
