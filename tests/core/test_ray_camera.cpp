#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "core/raycast/RayCamera.h"

using namespace cardio;

namespace {

// Inverse of an orthographic projection: NDC (x, y, z) -> world (sx x, sy y, z0 + dz z).
RayCamera::Matrix4 orthographicInverse(double sx, double sy, double z0, double dz) {
  return {sx, 0, 0, 0, 0, sy, 0, 0, 0, 0, dz, z0, 0, 0, 0, 1};
}

// Inverse of the OpenGL perspective matrix (camera at the origin looking down -z).
RayCamera::Matrix4 perspectiveInverse(double f, double aspect, double n, double fa) {
  return {aspect / f,
          0,
          0,
          0,
          0,
          1 / f,
          0,
          0,
          0,
          0,
          0,
          -1,
          0,
          0,
          (n - fa) / (2 * n * fa),
          (n + fa) / (2 * n * fa)};
}

}  // namespace

TEST(IntersectBox, HitsMissesAndParallelRays) {
  const Vec3 lo{0, 0, 0}, hi{4, 2, 1};
  RayInterval r = intersectBox({-1, 1, 0.5}, {1, 0, 0}, lo, hi);
  EXPECT_DOUBLE_EQ(r.enter, 1.0);
  EXPECT_DOUBLE_EQ(r.exit, 5.0);
  r = intersectBox({5, 1, 0.5}, {-1, 0, 0}, lo, hi);  // from the other side
  EXPECT_DOUBLE_EQ(r.enter, 1.0);
  EXPECT_DOUBLE_EQ(r.exit, 5.0);
  EXPECT_TRUE(intersectBox({-1, 3, 0.5}, {1, 0, 0}, lo, hi).empty());     // parallel, outside
  EXPECT_TRUE(intersectBox({-1, -1, 0.5}, {1, 0.1, 0}, lo, hi).empty());  // passes below
  const double s = 1 / std::sqrt(3.0);
  r = intersectBox({-1, -1, -1}, {s, s, s}, {0, 0, 0}, {1, 1, 1});  // corner to corner
  EXPECT_NEAR(r.enter, std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(r.exit, 2 * std::sqrt(3.0), 1e-12);
}

TEST(RayCamera, PixelCentresFollowTheContract) {
  // 4 x 2 image over x in [-2, 2], y in [-1, 1]: pixel centres at x = -1.5, -0.5, 0.5, 1.5.
  const RayCamera cam(orthographicInverse(2, 1, -10, 5), 4, 2);
  const Ray r = cam.pixelRay(0, 0);
  EXPECT_NEAR(r.origin[0], -1.5, 1e-12);
  EXPECT_NEAR(r.origin[1], -0.5, 1e-12);
  EXPECT_NEAR(r.origin[2], -15, 1e-12);  // NDC z = -1 is the near plane
  EXPECT_NEAR(r.direction[2], 1.0, 1e-12);
  EXPECT_NEAR(r.length, 10.0, 1e-12);
  const Ray top = cam.pixelRay(3, 1);  // py = 1 is the top row
  EXPECT_NEAR(top.origin[0], 1.5, 1e-12);
  EXPECT_NEAR(top.origin[1], 0.5, 1e-12);
}

TEST(RayCamera, PerspectiveRaysConvergeAtTheEye) {
  const double f = 1 / std::tan(15 * M_PI / 180);
  const RayCamera cam(perspectiveInverse(f, 1.5, 2, 50), 30, 20);
  for (int px : {0, 7, 29})
    for (int py : {0, 11, 19}) {
      const Ray r = cam.pixelRay(px, py);
      EXPECT_NEAR(std::hypot(r.direction[0], r.direction[1], r.direction[2]), 1.0, 1e-12);
      // origin is on the near plane z = -2 and the ray extended backwards meets the eye (origin)
      EXPECT_NEAR(r.origin[2], -2, 1e-9);
      const double back = r.origin[2] / r.direction[2];
      for (int a = 0; a < 3; ++a) EXPECT_NEAR(r.origin[a] - back * r.direction[a], 0, 1e-9);
      // near-to-far distance and depth distances along the ray
      EXPECT_NEAR(r.length, 48 / -r.direction[2], 1e-9);
      EXPECT_NEAR(cam.depthDistance(px, py, 0.0), 0.0, 1e-9);
      EXPECT_NEAR(cam.depthDistance(px, py, 1.0), r.length, 1e-9);
    }
  // Window depth is hyperbolic in eye distance: NDC z = (f+n)/(f-n) - 2fn/((f-n) d).
  const double eyeDistance = 10, ndcZ = 52.0 / 48 - 200.0 / (48 * eyeDistance);
  const Ray r = cam.pixelRay(15, 10);
  EXPECT_NEAR(cam.depthDistance(15, 10, 0.5 * (ndcZ + 1)), (eyeDistance - 2) / -r.direction[2],
              1e-9);
}

TEST(RayCamera, ClipsToTheVoxelCentreBoxInIndexSpace) {
  VolumeGeometry g;
  g.dimensions = {11, 5, 3};
  g.spacing = {0.5, 2.0, 1.25};
  g.origin = {10, 20, 30};
  // Along +x through the box centre: the box spans x = 10 .. 15 (voxel centres).
  Ray ray{{0, 24, 31.25}, {1, 0, 0}, 100};
  RayInterval r = RayCamera::clipToVolume(ray, g);
  EXPECT_NEAR(r.enter, 10, 1e-12);
  EXPECT_NEAR(r.exit, 15, 1e-12);
  // Camera inside the box: the ray starts at the near plane (t = 0).
  ray.origin = {12, 24, 31.25};
  r = RayCamera::clipToVolume(ray, g);
  EXPECT_DOUBLE_EQ(r.enter, 0.0);
  EXPECT_NEAR(r.exit, 3, 1e-12);
  // Box behind the camera: nothing.
  ray.origin = {20, 24, 31.25};
  EXPECT_TRUE(RayCamera::clipToVolume(ray, g).empty());
  // Oblique direction matrix: i runs along world +y, j along world -x.
  g.direction = Mat3{{{0, -1, 0}, {1, 0, 0}, {0, 0, 1}}};
  g.origin = {0, 0, 0};
  // i spans world y 0 .. 5, j spans world x 0 .. -8.
  ray = {{-4, -3, 1}, {0, 1, 0}, 100};
  r = RayCamera::clipToVolume(ray, g);
  EXPECT_NEAR(r.enter, 3, 1e-12);
  EXPECT_NEAR(r.exit, 8, 1e-12);
  ray.origin = {1, -3, 1};  // x = 1 is outside j's range
  EXPECT_TRUE(RayCamera::clipToVolume(ray, g).empty());
}

TEST(RayCamera, RejectsBadInput) {
  EXPECT_THROW(RayCamera(orthographicInverse(1, 1, 0, 1), 0, 10), std::invalid_argument);
  auto m = orthographicInverse(1, 1, 0, 1);
  m[5] = std::nan("");
  EXPECT_THROW(RayCamera(m, 10, 10), std::invalid_argument);
  RayCamera::Matrix4 singular{};
  EXPECT_THROW(RayCamera(singular, 10, 10), std::invalid_argument);
}
