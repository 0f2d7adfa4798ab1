#include <gtest/gtest.h>

#include <random>

#include "core/raycast/EmptySpaceGrid.h"

using namespace cardio;

namespace {

Volume airVolume(int nx, int ny, int nz) {
  VolumeGeometry g;
  g.dimensions = {nx, ny, nz};
  return Volume(g, -1000);
}

TransferFunction visibleAbove(double hu) {
  TransferFunction tf;
  tf.addOpacity(hu - 1, 0.0);
  tf.addOpacity(hu, 0.5);
  tf.addColor(0, {1, 1, 1});
  return tf;
}

}  // namespace

TEST(EmptySpaceGrid, CountsBlocksOfEightCells) {
  EXPECT_EQ(EmptySpaceGrid(airVolume(17, 9, 1)).blockCounts(), (std::array<int, 3>{2, 1, 1}));
  EXPECT_EQ(EmptySpaceGrid(airVolume(18, 10, 2)).blockCounts(), (std::array<int, 3>{3, 2, 1}));
}

TEST(EmptySpaceGrid, RangesIncludeTheOneVoxelApron) {
  Volume v = airVolume(25, 9, 9);
  v.at(9, 4, 4) = 500;   // block 0 reaches voxel 9 through its apron, block 1 owns it
  v.at(17, 4, 4) = 300;  // blocks 1 (apron up to 17) and 2 (from 16)
  const EmptySpaceGrid grid(v);
  ASSERT_EQ(grid.blockCount(), 3u);
  EXPECT_EQ(grid.maximum()[0], 500);
  EXPECT_EQ(grid.maximum()[1], 500);
  EXPECT_EQ(grid.maximum()[2], 300);
  v.at(9, 4, 4) = -1000;
  v.at(10, 4, 4) = 500;  // beyond block 0's apron
  const EmptySpaceGrid moved(v);
  EXPECT_EQ(moved.maximum()[0], -1000);
  EXPECT_EQ(moved.minimum()[0], -1000);
  EXPECT_EQ(moved.maximum()[1], 500);
}

TEST(EmptySpaceGrid, ClassifiesWithTheTransferFunctionAndAMargin) {
  Volume v = airVolume(25, 9, 9);
  v.at(20, 4, 4) = 120;
  EmptySpaceGrid grid(v);
  grid.classify(visibleAbove(100));
  EXPECT_TRUE(grid.isEmpty(3.0, 4.0, 4.0));
  EXPECT_FALSE(grid.isEmpty(20.5, 4.0, 4.0));
  EXPECT_TRUE(grid.isEmpty(-5.0, 4.0, 4.0));  // clamped to block 0
  EXPECT_EQ(grid.emptyFlags(), (std::vector<std::uint8_t>{1, 1, 0}));
  grid.classify(visibleAbove(130));
  EXPECT_EQ(grid.emptyFlags(), (std::vector<std::uint8_t>{1, 1, 1}));
  grid.classify(visibleAbove(130), 20.0);  // widened by 20 HU: 120 + 20 reaches the ramp
  EXPECT_EQ(grid.emptyFlags(), (std::vector<std::uint8_t>{1, 1, 0}));
}

TEST(EmptySpaceGrid, EverySampleNearAnEmptyBlockIsInvisible) {
  // The apron guarantee the raycaster relies on: a trilinear sample within one voxel of an
  // empty block has zero opacity.
  VolumeGeometry g;
  g.dimensions = {30, 27, 20};
  Volume v(g);
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> hu(-1000, 400);
  for (int k = 0; k < 20; ++k)
    for (int j = 0; j < 27; ++j)
      for (int i = 0; i < 30; ++i)  // visible speckle only in the x < 12 slab
        v.at(i, j, k) = int16_t(i < 12 && hu(rng) > 300 ? 350 : hu(rng) / 4 - 800);
  const TransferFunction tf = visibleAbove(0);
  EmptySpaceGrid grid(v);
  grid.classify(tf);
  std::uniform_real_distribution<double> unit(0, 1);
  int checked = 0;
  for (int bz = 0; bz < grid.blockCounts()[2]; ++bz)
    for (int by = 0; by < grid.blockCounts()[1]; ++by)
      for (int bx = 0; bx < grid.blockCounts()[0]; ++bx) {
        if (!grid.emptyFlags()[grid.blockIndex({bx, by, bz})]) continue;
        for (int s = 0; s < 200; ++s) {
          const double i = 8 * bx - 1 + 10 * unit(rng), j = 8 * by - 1 + 10 * unit(rng),
                       k = 8 * bz - 1 + 10 * unit(rng);
          ASSERT_EQ(tf.opacity(v.sample(i, j, k)), 0.0) << i << " " << j << " " << k;
          ++checked;
        }
      }
  EXPECT_GT(checked, 0);
}
