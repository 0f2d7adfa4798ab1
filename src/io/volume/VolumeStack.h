#pragma once
// What one volume file holds: one volume (3D) or one per cardiac phase (4D), of one geometry,
// with the R-R timing the file may store.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "core/Volume.h"

namespace cardio {

// R-R timing a file may store with its phases.
struct CardiacTiming {
  std::vector<double> rrPercent;       // one per volume; empty when the file does not say
  std::optional<double> rrIntervalMs;  // empty when the file does not say
};

struct VolumeStack {
  std::vector<Volume> volumes;
  CardiacTiming timing;

  // How messages name phase `k` of `phases` read from `path`: the path alone for a 3D file.
  static std::string phaseSource(const std::string& path, std::size_t k, std::size_t phases) {
    return phases > 1 ? path + " (phase " + std::to_string(k) + ")" : path;
  }
};

}  // namespace cardio
