// VTK's 27 cropping regions as plain geometry (core/raycast/CroppingRegions): the region numbering
// of vtkVolumeMapper::SetCroppingRegionFlags, VTK's presets, and the kept pieces of a ray, against
// hand-computed intervals.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "core/raycast/CroppingRegions.h"

namespace cardio {
namespace {

// Planes at 10 and 20 on every axis, given in reversed order on y (VTK allows either).
const std::array<double, 6> kPlanes{10.0, 20.0, 20.0, 10.0, 10.0, 20.0};

TEST(CroppingRegions, NumbersRegionsXFastestThenYThenZ) {
  const CroppingRegions c(kPlanes, CroppingRegions::kAllRegions);
  EXPECT_EQ(c.region({0, 0, 0}), 0);
  EXPECT_EQ(c.region({15, 0, 0}), 1);
  EXPECT_EQ(c.region({25, 0, 0}), 2);
  EXPECT_EQ(c.region({0, 15, 0}), 3);
  EXPECT_EQ(c.region({15, 15, 15}), 13);  // the subvolume
  EXPECT_EQ(c.region({25, 25, 25}), 26);
  EXPECT_EQ(c.low()[1], 10.0);
  EXPECT_EQ(c.high()[1], 20.0);
}

TEST(CroppingRegions, PresetsKeepVtksRegions) {
  // Fence: at least two coordinates between the planes; cross: the centre and its 6 neighbours.
  const Vec3 centre{15, 15, 15}, face{15, 15, 25}, edge{15, 25, 25}, corner{25, 25, 25};
  const CroppingRegions sub(kPlanes, CroppingRegions::kSubVolume);
  const CroppingRegions fence(kPlanes, CroppingRegions::kFence);
  const CroppingRegions cross(kPlanes, CroppingRegions::kCross);
  const CroppingRegions invertedCross(kPlanes, CroppingRegions::kInvertedCross);
  const CroppingRegions invertedFence(kPlanes, CroppingRegions::kInvertedFence);
  EXPECT_TRUE(sub.keeps(centre) && !sub.keeps(face));
  EXPECT_TRUE(fence.keeps(centre) && fence.keeps(face) && fence.keeps(edge));
  EXPECT_FALSE(fence.keeps(corner));
  EXPECT_TRUE(cross.keeps(centre) && cross.keeps(face));
  EXPECT_FALSE(cross.keeps(edge) || cross.keeps(corner));
  EXPECT_FALSE(invertedCross.keeps(centre) || invertedCross.keeps(face));
  EXPECT_TRUE(invertedCross.keeps(edge) && invertedCross.keeps(corner));
  EXPECT_TRUE(invertedFence.keeps(corner));
  EXPECT_FALSE(invertedFence.keeps(edge) || invertedFence.keeps(centre));
  EXPECT_TRUE(sub.isBox());
  EXPECT_TRUE(CroppingRegions(kPlanes, 0).isBox());
  EXPECT_TRUE(CroppingRegions(kPlanes, 0x7 | 0x38).isBox());  // regions 0-5: a 3 x 2 x 1 box
  EXPECT_FALSE(fence.isBox() || cross.isBox() || invertedFence.isBox() || invertedCross.isBox());
}

TEST(CroppingRegions, CutsARayAtThePlanesItCrosses) {
  CroppingRegions::Intervals out;
  // Along x through the centre line (y = z = 15): regions 12, 13, 14 in turn.
  const Vec3 o{0, 15, 15}, d{1, 0, 0};
  ASSERT_EQ(CroppingRegions(kPlanes, CroppingRegions::kSubVolume).keptIntervals(o, d, 0, 30, out),
            1);
  EXPECT_DOUBLE_EQ(out[0].enter, 10.0);
  EXPECT_DOUBLE_EQ(out[0].exit, 20.0);
  // Keeping both outer pieces: two intervals; keeping all three: one, merged.
  const int outer = (1 << 12) | (1 << 14);
  ASSERT_EQ(CroppingRegions(kPlanes, outer).keptIntervals(o, d, 5, 28, out), 2);
  EXPECT_DOUBLE_EQ(out[0].enter, 5.0);
  EXPECT_DOUBLE_EQ(out[0].exit, 10.0);
  EXPECT_DOUBLE_EQ(out[1].enter, 20.0);
  EXPECT_DOUBLE_EQ(out[1].exit, 28.0);
  ASSERT_EQ(CroppingRegions(kPlanes, CroppingRegions::kFence).keptIntervals(o, d, 5, 28, out), 1);
  EXPECT_DOUBLE_EQ(out[0].enter, 5.0);
  EXPECT_DOUBLE_EQ(out[0].exit, 28.0);
  // A ray travelling backwards (t grows while x falls) meets the pieces in reverse order.
  ASSERT_EQ(CroppingRegions(kPlanes, 1 << 12).keptIntervals({30, 15, 15}, {-2, 0, 0}, 0, 15, out),
            1);
  EXPECT_DOUBLE_EQ(out[0].enter, 10.0);
  EXPECT_DOUBLE_EQ(out[0].exit, 15.0);
  // The diagonal crosses all planes at once: corner 0, the subvolume, corner 26; the inverted
  // cross keeps the two corners only.
  const Vec3 diagonal{1, 1, 1};
  ASSERT_EQ(CroppingRegions(kPlanes, CroppingRegions::kInvertedCross)
                .keptIntervals({0, 0, 0}, diagonal, 0, 30, out),
            2);
  EXPECT_DOUBLE_EQ(out[0].exit, 10.0);
  EXPECT_DOUBLE_EQ(out[1].enter, 20.0);
  // Nothing kept: no interval.
  EXPECT_EQ(CroppingRegions(kPlanes, 0).keptIntervals(o, d, 0, 30, out), 0);
}

TEST(CroppingRegions, AlternatingRegionsGiveFourPieces) {
  // Planes staggered so that a diagonal crosses all six at distinct points: x at 10/20, y at
  // 12/22, z at 14/24. Pieces (regions): 0, 1, 4, 13, 14, 17, 26; keep 0, 4, 14 and 26.
  const CroppingRegions c({10, 20, 12, 22, 14, 24}, (1 << 0) | (1 << 4) | (1 << 14) | (1 << 26));
  CroppingRegions::Intervals out;
  ASSERT_EQ(c.keptIntervals({0, 0, 0}, {1, 1, 1}, 0, 40, out), 4);
  const double expected[4][2] = {{0, 10}, {12, 14}, {20, 22}, {24, 40}};
  for (int i = 0; i < 4; ++i) {
    EXPECT_DOUBLE_EQ(out[i].enter, expected[i][0]) << i;
    EXPECT_DOUBLE_EQ(out[i].exit, expected[i][1]) << i;
  }
}

TEST(CroppingRegions, RefusesBadPlanesAndFlags) {
  EXPECT_THROW(CroppingRegions(std::array<double, 6>{0, 1, 0, 1, 0, std::nan("")}, 1),
               std::invalid_argument);
  EXPECT_THROW(CroppingRegions(kPlanes, 1 << 27), std::invalid_argument);
  EXPECT_THROW(CroppingRegions(kPlanes, -1), std::invalid_argument);
}

}  // namespace
}  // namespace cardio
