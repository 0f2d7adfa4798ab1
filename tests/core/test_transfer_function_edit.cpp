// The editor's edits on a transfer function: nodes stay in strictly increasing HU, values in
// [0, 1], neither list empties, and the function evaluates as the edited nodes say.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "core/raycast/TransferFunctionEdit.h"

namespace cardio {
namespace {

TransferFunction threePoints() {
  TransferFunction tf;
  tf.addOpacity(0, 0.0);
  tf.addOpacity(100, 0.5);
  tf.addOpacity(200, 0.2);
  tf.addColor(0, {0, 0, 0});
  tf.addColor(200, {1, 1, 1});
  return tf;
}

void expectStrictlyIncreasing(const std::vector<TransferFunction::Node>& nodes) {
  for (std::size_t i = 1; i < nodes.size(); ++i) EXPECT_LT(nodes[i - 1].hu, nodes[i].hu) << i;
}

TEST(TransferFunctionEdit, AddedPointsGoInHuOrderAndShapeTheCurve) {
  TransferFunctionEdit edit(threePoints());
  EXPECT_EQ(edit.addOpacityPoint(150, 0.9), 2u);
  EXPECT_EQ(edit.addOpacityPoint(-50, 0.1), 0u);
  const TransferFunction& tf = edit.transferFunction();
  ASSERT_EQ(tf.opacityNodes().size(), 5u);
  expectStrictlyIncreasing(tf.opacityNodes());
  EXPECT_DOUBLE_EQ(tf.opacity(150), 0.9);
  EXPECT_DOUBLE_EQ(tf.opacity(125), 0.7);  // half-way between 0.5 at 100 and 0.9 at 150
  // A point at an existing HU replaces it; opacity is clamped into [0, 1].
  EXPECT_EQ(edit.addOpacityPoint(100, 3.0), 2u);
  EXPECT_EQ(edit.transferFunction().opacityNodes().size(), 5u);
  EXPECT_NEAR(edit.transferFunction().opacity(100), 1.0, 2e-6);  // capped below 1
  EXPECT_THROW(edit.addOpacityPoint(NAN, 0.1), std::invalid_argument);
  EXPECT_THROW(edit.addOpacityPoint(10, NAN), std::invalid_argument);
}

TEST(TransferFunctionEdit, AMovedPointStaysBetweenItsNeighbours) {
  TransferFunctionEdit edit(threePoints());
  const std::uint64_t before = edit.transferFunction().revision();
  EXPECT_DOUBLE_EQ(edit.moveOpacityPoint(1, 130, 0.25), 130);
  EXPECT_GT(edit.transferFunction().revision(), before);
  EXPECT_DOUBLE_EQ(edit.transferFunction().opacity(130), 0.25);
  // Dragged past the right neighbour (200): stops one gap before it, keeps its index.
  EXPECT_DOUBLE_EQ(edit.moveOpacityPoint(1, 500, 0.3), 200 - TransferFunctionEdit::kMinGapHu);
  EXPECT_DOUBLE_EQ(edit.moveOpacityPoint(1, -500, -2), 0 + TransferFunctionEdit::kMinGapHu);
  EXPECT_DOUBLE_EQ(edit.transferFunction().opacityNodes()[1].value[0], 0.0);
  // The end points move freely outwards.
  EXPECT_DOUBLE_EQ(edit.moveOpacityPoint(2, 900, 0.4), 900);
  EXPECT_DOUBLE_EQ(edit.moveOpacityPoint(0, -1024, 0), -1024);
  expectStrictlyIncreasing(edit.transferFunction().opacityNodes());
  EXPECT_THROW(edit.moveOpacityPoint(3, 0, 0), std::out_of_range);
}

TEST(TransferFunctionEdit, RemovingKeepsAtLeastOnePointAndOneStop) {
  TransferFunctionEdit edit(threePoints());
  EXPECT_TRUE(edit.removeOpacityPoint(1));
  EXPECT_DOUBLE_EQ(edit.transferFunction().opacity(100), 0.1);  // now 0 at 0 to 0.2 at 200
  EXPECT_TRUE(edit.removeOpacityPoint(0));
  EXPECT_FALSE(edit.removeOpacityPoint(0));
  ASSERT_EQ(edit.transferFunction().opacityNodes().size(), 1u);
  EXPECT_DOUBLE_EQ(edit.transferFunction().opacity(-500), 0.2);
  EXPECT_THROW(edit.removeOpacityPoint(1), std::out_of_range);
  EXPECT_TRUE(edit.removeColorStop(0));
  EXPECT_FALSE(edit.removeColorStop(0));
  EXPECT_EQ(edit.transferFunction().colorNodes().size(), 1u);
}

TEST(TransferFunctionEdit, ColourStopsAddMoveAndRecolour) {
  TransferFunctionEdit edit(threePoints());
  EXPECT_EQ(edit.addColorStop(100, {1, 0, 0}), 1u);
  EXPECT_DOUBLE_EQ(edit.transferFunction().color(50)[0], 0.5);
  edit.recolorStop(1, {0, 2, -1});  // clamped
  EXPECT_EQ(edit.transferFunction().color(100), (Rgb{0, 1, 0}));
  EXPECT_DOUBLE_EQ(edit.moveColorStop(1, 150), 150);
  EXPECT_EQ(edit.transferFunction().color(150), (Rgb{0, 1, 0}));
  EXPECT_DOUBLE_EQ(edit.moveColorStop(1, 250), 200 - TransferFunctionEdit::kMinGapHu);
  EXPECT_EQ(edit.transferFunction().colorNodes().size(), 3u);
  expectStrictlyIncreasing(edit.transferFunction().colorNodes());
  EXPECT_THROW(edit.recolorStop(7, {0, 0, 0}), std::out_of_range);
  EXPECT_THROW(edit.addColorStop(INFINITY, {0, 0, 0}), std::invalid_argument);
  // The opacity points are untouched by colour edits.
  EXPECT_EQ(edit.transferFunction().opacityNodes().size(), 3u);
}

TEST(TransferFunction, RemoveDropsTheNodeAtAnIndex) {
  TransferFunction tf = threePoints();
  tf.removeOpacity(2);
  EXPECT_DOUBLE_EQ(tf.opacity(300), 0.5);
  tf.removeColor(0);
  EXPECT_EQ(tf.color(0), (Rgb{1, 1, 1}));
  EXPECT_THROW(tf.removeOpacity(2), std::out_of_range);
  EXPECT_THROW(tf.removeColor(1), std::out_of_range);
}

}  // namespace
}  // namespace cardio
