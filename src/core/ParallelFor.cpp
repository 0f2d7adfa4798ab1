#include "core/ParallelFor.h"

#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

namespace cardio {

void parallelFor(long count, const std::function<void(long)>& task) {
  std::atomic<long> next{0};
  auto work = [&] {
    for (long t = next++; t < count; t = next++) task(t);
  };
  const long cores = std::max(1u, std::min(std::thread::hardware_concurrency(), 64u));
  std::vector<std::thread> pool;
  for (long i = 1; i < std::min(cores, count); ++i) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
}

}  // namespace cardio
