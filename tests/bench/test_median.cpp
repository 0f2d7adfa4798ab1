#include <gtest/gtest.h>

#include <stdexcept>

#include "core/Median.h"

using namespace cardio;

// The bench's frame times: a true median, so two frames give their mean, not the slower one.
TEST(Median, EvenCountsAverageTheMiddlePair) {
  EXPECT_DOUBLE_EQ(median({10, 30}), 20);
  EXPECT_DOUBLE_EQ(median({40, 10, 30, 20}), 25);
}

TEST(Median, OddCountsTakeTheMiddleFrameWhateverTheOrder) {
  EXPECT_DOUBLE_EQ(median({7}), 7);
  EXPECT_DOUBLE_EQ(median({9, 1, 5}), 5);
  EXPECT_DOUBLE_EQ(median({100, 2, 3, 1, 4}), 3);  // one slow frame does not move it
}

TEST(Median, OfNothingIsRefused) { EXPECT_THROW(median({}), std::invalid_argument); }
