#include "bench/InterleavedTiming.h"

#include <algorithm>
#include <chrono>

namespace cardio {

std::vector<double> interleavedMedians(int repeats,
                                       const std::vector<std::function<void()>>& runs) {
  using Clock = std::chrono::steady_clock;
  for (const auto& run : runs) run();  // warm-up: first touch, shader compile, texture upload
  std::vector<std::vector<double>> ms(runs.size());
  for (int r = 0; r < repeats; ++r)
    for (std::size_t k = 0; k < runs.size(); ++k) {
      const auto t0 = Clock::now();
      runs[k]();
      ms[k].push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    }
  std::vector<double> medians;
  for (auto& m : ms) {
    std::nth_element(m.begin(), m.begin() + m.size() / 2, m.end());
    medians.push_back(m[m.size() / 2]);
  }
  return medians;
}

}  // namespace cardio
