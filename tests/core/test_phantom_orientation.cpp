// The voxelised phantom is in LPS (x to the patient's left, y posterior, z superior): measured on
// its voxels through the geometry, so a flipped axis in the voxeliser or the geometry fails here
// (docs/ORIENTATION.md). noise=0 keeps every class at its exact HU.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "core/phantom/HeartPhantom.h"

namespace cardio {
namespace {

struct Centroid {
  Vec3 mm{0, 0, 0};
  std::size_t count = 0;
};

Centroid centroidOf(const Volume& v, const std::function<bool(int16_t hu, const Vec3& p)>& pick) {
  const auto& d = v.dimensions();
  Centroid c;
  for (int k = 0; k < d[2]; ++k)
    for (int j = 0; j < d[1]; ++j)
      for (int i = 0; i < d[0]; ++i) {
        const Vec3 p = v.geometry().voxelToWorld({double(i), double(j), double(k)});
        if (!pick(v.at(i, j, k), p)) continue;
        for (int a = 0; a < 3; ++a) c.mm[a] += p[a];
        ++c.count;
      }
  for (double& m : c.mm) m /= std::max<std::size_t>(c.count, 1);
  return c;
}

bool near(int16_t hu, double target) { return std::abs(hu - target) < 1.0; }

class PhantomOrientation : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    volume = new Volume(
        HeartPhantom(PhantomOptions::parse("size=80,phases=1,noise=0")).generate().phase(0).volume);
  }
  static void TearDownTestSuite() {
    delete volume;
    volume = nullptr;
  }
  static Volume* volume;
};
Volume* PhantomOrientation::volume = nullptr;

// Left-heart blood (LV, LA, aorta, pulmonary veins) lies to the patient's left of right-heart
// blood (RV, RA, pulmonary artery, venae cavae), and left of the body's midline.
TEST_F(PhantomOrientation, LeftHeartOnThePatientsLeft) {
  const Centroid left = centroidOf(
      *volume, [](int16_t hu, const Vec3&) { return near(hu, PhantomAnatomy::kLeftBloodHu); });
  const Centroid right = centroidOf(
      *volume, [](int16_t hu, const Vec3&) { return near(hu, PhantomAnatomy::kRightBloodHu); });
  const Centroid body = centroidOf(*volume, [](int16_t hu, const Vec3&) { return hu > -500; });
  ASSERT_GT(left.count, 1000u);
  ASSERT_GT(right.count, 1000u);
  std::printf("LPS x (mm): left blood %.1f, right blood %.1f, body %.1f\n", left.mm[0], right.mm[0],
              body.mm[0]);
  EXPECT_GT(left.mm[0], right.mm[0] + 10.0);
  EXPECT_GT(left.mm[0], body.mm[0]);
}

// The spine (the densest bone, >= 700 HU, near the midline) is posterior of the heart.
TEST_F(PhantomOrientation, SpinePosterior) {
  const Centroid spine = centroidOf(
      *volume, [](int16_t hu, const Vec3& p) { return hu >= 700 && std::abs(p[0]) < 25.0; });
  const Centroid blood = centroidOf(*volume, [](int16_t hu, const Vec3&) {
    return near(hu, PhantomAnatomy::kLeftBloodHu) || near(hu, PhantomAnatomy::kRightBloodHu);
  });
  ASSERT_GT(spine.count, 500u);
  std::printf("LPS y (mm): spine %.1f, blood %.1f\n", spine.mm[1], blood.mm[1]);
  EXPECT_GT(spine.mm[1], blood.mm[1] + 30.0);
}

// The aortic arch is superior: above the heart the left-heart blood runs in two limbs and the
// arch between them, below it only the descending aorta, so the upper band holds over 1.5 times
// as much of it (2.4 times here; a z-flipped volume would hold less than half).
TEST_F(PhantomOrientation, AorticArchSuperior) {
  auto leftBloodIn = [&](double zLow, double zHigh) {
    return centroidOf(*volume,
                      [&](int16_t hu, const Vec3& p) {
                        return near(hu, PhantomAnatomy::kLeftBloodHu) && p[2] >= zLow &&
                               p[2] < zHigh;
                      })
        .count;
  };
  const std::size_t upper = leftBloodIn(55, 95), lower = leftBloodIn(-95, -55);
  std::printf("left-heart blood voxels: z in [55, 95) mm %zu, z in [-95, -55) mm %zu\n", upper,
              lower);
  ASSERT_GT(lower, 0u);
  EXPECT_GT(2 * upper, 3 * lower);
}

}  // namespace
}  // namespace cardio
