#pragma once
// Faults injected into a played-back signal (synthetic or file), to exercise the gating's
// fallbacks: `dropout=T:D` (no samples for D s from signal time T: the source stalls),
// `burst=T:D` (1 mV RMS of white noise added, as from muscle or a loose electrode) and
// `disconnect=T:D` (the leads come off: no samples, state disconnected). Several windows of a
// kind are separated by ';', e.g. `dropout=5:1;12:0.5`.
#include <set>
#include <string>
#include <vector>

#include "core/KeyValueList.h"

namespace cardio {

class EcgFaultPlan {
 public:
  enum class Fault { None, Dropout, Burst, Disconnect };
  static constexpr double kBurstRmsMv = 1.0;

  // The spec keys this plan reads.
  static const std::set<std::string>& keys();
  // Throws std::invalid_argument naming `what` and the key for a window that is not T:D with
  // T >= 0 and D > 0.
  static EcgFaultPlan parse(const KeyValueList& kv, const std::string& what);

  // The fault at signal time t (s); disconnect wins over dropout over burst where they overlap.
  Fault at(double t) const;
  bool empty() const { return dropout_.empty() && burst_.empty() && disconnect_.empty(); }

 private:
  struct Window {
    double startS, endS;
  };
  static std::vector<Window> windows(const KeyValueList& kv, const std::string& key,
                                     const std::string& what);
  static bool inside(const std::vector<Window>& windows, double t);

  std::vector<Window> dropout_, burst_, disconnect_;
};

}  // namespace cardio
