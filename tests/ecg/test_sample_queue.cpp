#include <gtest/gtest.h>

#include <cstdint>
#include <thread>

#include "ecg/SampleQueue.h"

namespace cardio {
namespace {

TEST(SampleQueue, CapacityIsAPowerOfTwoAndFullAndEmptyAreReported) {
  SampleQueue<int> queue(5);
  EXPECT_EQ(queue.capacity(), 8u);
  int v = 0;
  EXPECT_FALSE(queue.pop(v));
  for (int i = 0; i < 8; ++i) EXPECT_TRUE(queue.push(i));
  EXPECT_FALSE(queue.push(99));  // full: nothing stored
  EXPECT_EQ(queue.size(), 8u);
  for (int i = 0; i < 8; ++i) {
    ASSERT_TRUE(queue.pop(v));
    EXPECT_EQ(v, i);
  }
  EXPECT_FALSE(queue.pop(v));
}

// A producer and a consumer thread hammer a small queue: every item arrives once, in order,
// and intact (both halves of the pair written before the slot was published).
TEST(SampleQueue, TwoThreadsPassEveryItemInOrder) {
  struct Item {
    std::uint64_t index, check;
  };
  constexpr std::uint64_t kItems = 300'000;
  SampleQueue<Item> queue(64);
  std::thread producer([&] {
    for (std::uint64_t i = 0; i < kItems;) {
      if (queue.push({i, ~i})) {
        ++i;
      } else {
        std::this_thread::yield();
      }
    }
  });
  std::uint64_t expected = 0, torn = 0, outOfOrder = 0;
  while (expected < kItems) {
    Item item{};
    if (!queue.pop(item)) {
      std::this_thread::yield();
      continue;
    }
    if (item.check != ~item.index) ++torn;
    if (item.index != expected) ++outOfOrder;
    expected = item.index + 1;
  }
  producer.join();
  EXPECT_EQ(torn, 0u);
  EXPECT_EQ(outOfOrder, 0u);
  EXPECT_EQ(queue.size(), 0u);
}

}  // namespace
}  // namespace cardio
