#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include <cmath>

#include "core/raycast/PreIntegrationTable.h"
#include "core/raycast/TransferFunction.h"
#include "support/ShippedPreset.h"

using namespace cardio;

TEST(TransferFunction, InterpolatesColourAndOpacityLinearly) {
  TransferFunction tf;
  tf.addOpacity(0, 0.0);
  tf.addOpacity(100, 0.5);
  tf.addColor(0, {0, 0, 0});
  tf.addColor(100, {1, 0.5, 0});
  EXPECT_DOUBLE_EQ(tf.opacity(50), 0.25);
  EXPECT_DOUBLE_EQ(tf.color(50)[0], 0.5);
  EXPECT_DOUBLE_EQ(tf.color(50)[1], 0.25);
  EXPECT_DOUBLE_EQ(tf.opacity(-500), 0.0);  // clamps below
  EXPECT_DOUBLE_EQ(tf.opacity(5000), 0.5);  // clamps above
  // Opacity per unit distance: tau = -ln(1 - alpha) / unit.
  EXPECT_NEAR(tf.extinction(100), std::log(2.0), 1e-12);
}

TEST(TransferFunction, MaxOpacityFindsInteriorNodes) {
  TransferFunction tf;
  tf.addOpacity(0, 0.0);
  tf.addOpacity(100, 0.8);
  tf.addOpacity(200, 0.0);
  EXPECT_DOUBLE_EQ(tf.maxOpacity(-50, -10), 0.0);
  EXPECT_DOUBLE_EQ(tf.maxOpacity(50, 150), 0.8);
  EXPECT_DOUBLE_EQ(tf.maxOpacity(250, 400), 0.0);
  EXPECT_GT(tf.maxOpacity(150, 400), 0.0);
}

TEST(TransferFunction, RejectsBadNodesAndPresets) {
  TransferFunction tf;
  EXPECT_THROW(tf.addOpacity(0, 1.5), std::invalid_argument);
  EXPECT_THROW(tf.addColor(0, {0, 2, 0}), std::invalid_argument);
  EXPECT_THROW(tf.addOpacity(NAN, 0.1), std::invalid_argument);
  EXPECT_THROW(TransferFunction(0.0), std::invalid_argument);
}

TEST(TransferFunction, JsonReloadsIdenticalNodes) {
  const TransferFunction tf = shippedPreset("cardiac");
  ASSERT_EQ(tf.opacityNodes().size(), 7u);
  const TransferFunction back = TransferFunction::fromJson(tf.toJson("round trip"));
  ASSERT_EQ(back.opacityNodes().size(), tf.opacityNodes().size());
  ASSERT_EQ(back.colorNodes().size(), tf.colorNodes().size());
  for (std::size_t i = 0; i < tf.opacityNodes().size(); ++i) {
    EXPECT_EQ(back.opacityNodes()[i].hu, tf.opacityNodes()[i].hu);
    EXPECT_EQ(back.opacityNodes()[i].value, tf.opacityNodes()[i].value);
  }
  for (std::size_t i = 0; i < tf.colorNodes().size(); ++i) {
    EXPECT_EQ(back.colorNodes()[i].hu, tf.colorNodes()[i].hu);
    EXPECT_EQ(back.colorNodes()[i].value, tf.colorNodes()[i].value);
  }
  EXPECT_EQ(back.unitDistanceMm(), tf.unitDistanceMm());
  EXPECT_EQ(back.lookupTable(256, -1024, 3071), tf.lookupTable(256, -1024, 3071));
}

TEST(TransferFunction, MalformedJsonSaysWhatIsWrong) {
  auto message = [](const std::string& text) {
    try {
      TransferFunction::fromJson(text);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message("{\"opacity\": [").find("not JSON"), std::string::npos);
  EXPECT_NE(message("{\"color\": [{\"hu\": 0, \"rgb\": [1, 1, 1]}]}").find("opacity"),
            std::string::npos);
  EXPECT_NE(message("{\"opacity\": [{\"hu\": 0, \"opacity\": 2}], "
                    "\"color\": [{\"hu\": 0, \"rgb\": [1, 1, 1]}]}")
                .find("opacity must be in [0, 1]"),
            std::string::npos);
  EXPECT_NE(message("{\"opacity\": [{\"hu\": 0, \"opacity\": 0.5}], "
                    "\"color\": [{\"hu\": 0, \"rgb\": [1, 1]}]}")
                .find("3 numbers"),
            std::string::npos);
  EXPECT_EQ(message("[1, 2]"), "not a JSON object");
}

TEST(TransferFunction, RevisionChangesOnEdit) {
  TransferFunction tf;
  const auto r0 = tf.revision();
  tf.addOpacity(10, 0.1);
  EXPECT_GT(tf.revision(), r0);
}

// Brute-force segment integral with linearly varying HU: the quantity the table approximates.
static PreIntegrationTable::Segment bruteForce(const TransferFunction& tf, double f, double b,
                                               double step) {
  const int n = 20000;
  double trans = 1, c[3] = {0, 0, 0};
  const double ds = step / n;
  for (int i = 0; i < n; ++i) {
    const double hu = f + (b - f) * (i + 0.5) / n;
    const double a = -std::expm1(-tf.extinction(hu) * ds);
    const Rgb rgb = tf.color(hu);
    for (int ch = 0; ch < 3; ++ch) c[ch] += trans * a * rgb[ch];
    trans *= 1 - a;
  }
  return {{c[0], c[1], c[2]}, 1 - trans};
}

TEST(PreIntegrationTable, MatchesBruteForceSegmentIntegral) {
  const TransferFunction tf = shippedPreset("cardiac");
  const PreIntegrationTable table(tf, 512, -1024, 3071);
  const double step = 0.25;  // mm: the table's self-attenuation approximation is O(step)
  for (auto [f, b] : {std::pair{100.0, 400.0}, {400.0, 100.0}, {250.0, 260.0}, {-800.0, 900.0}}) {
    const auto exact = bruteForce(tf, f, b, step);
    const auto got = table.segment(f, b, step);
    EXPECT_NEAR(got.alpha, exact.alpha, 2e-3 + 0.02 * exact.alpha) << f << " -> " << b;
    for (int ch = 0; ch < 3; ++ch)
      EXPECT_NEAR(got.color[ch], exact.color[ch], 2e-3 + 0.03 * exact.color[ch]);
  }
}

TEST(PreIntegrationTable, OpacityCorrectionIsExactForConstantSegments) {
  const TransferFunction tf = shippedPreset("cardiac");
  const PreIntegrationTable table(tf, 256, -1024, 3071);
  // Constant HU: alpha(step) = 1 - exp(-tau step) for every step, down to 1e-3 voxels.
  const double hu = table.huMin() + 100 * (table.huMax() - table.huMin()) / 255.0;
  for (double step : {1e-3, 0.01, 0.5, 1.0, 4.0}) {
    const auto s = table.segment(hu, hu, step);
    EXPECT_NEAR(s.alpha, -std::expm1(-tf.extinction(hu) * step), 1e-6 * (1 + step));
    EXPECT_TRUE(std::isfinite(s.color[0]));
  }
  // Two half steps compose to one full step.
  const auto half = table.segment(hu, hu, 0.5), full = table.segment(hu, hu, 1.0);
  EXPECT_NEAR(1 - (1 - half.alpha) * (1 - half.alpha), full.alpha, 1e-6);
}
