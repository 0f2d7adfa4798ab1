#pragma once
// Helpers for tests of live ECG sources: drain a source's queue while watching its state.
#include <chrono>
#include <functional>
#include <thread>
#include <vector>

#include "ecg/EcgSource.h"

namespace cardio {

// Pops readings into `out` and appends each new state to `states` until `done` holds (checked
// every millisecond) or `limitS` passes; returns whether `done` held. The limit only keeps a
// broken source from hanging the test.
inline bool watchSource(EcgSource& source, std::vector<EcgReading>& out,
                        std::vector<EcgSourceState>& states, const std::function<bool()>& done,
                        double limitS = 10) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(limitS);
  while (std::chrono::steady_clock::now() < until) {
    EcgReading r;
    while (source.queue().pop(r)) out.push_back(r);
    const EcgSourceState s = source.state();
    if (states.empty() || states.back() != s) states.push_back(s);
    if (done()) {
      while (source.queue().pop(r)) out.push_back(r);
      return true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return false;
}

// Whether `expected` occurs in `states` in this order (other states may come between).
inline bool inOrder(const std::vector<EcgSourceState>& states,
                    const std::vector<EcgSourceState>& expected) {
  std::size_t next = 0;
  for (const EcgSourceState s : states)
    if (next < expected.size() && s == expected[next]) ++next;
  return next == expected.size();
}

}  // namespace cardio
