#pragma once
// The HU histogram of a study, every voxel of every phase, drawn behind the transfer-function
// editor's opacity curve. Fixed-width bins over [huMin, huMax); values outside fall into the
// end bins, so every voxel is counted once, except padding (kPaddingHu), which is no tissue and
// is counted apart.
#include <cstdint>
#include <vector>

#include "core/PaddingHu.h"
#include "core/PhaseSeries.h"

namespace cardio {

class HuHistogram {
 public:
  // Throws std::invalid_argument for bins < 1 or huMax <= huMin.
  HuHistogram(const PhaseSeries& series, int bins, double huMin, double huMax);

  double huMin() const { return huMin_; }
  double huMax() const { return huMax_; }
  double binWidth() const { return (huMax_ - huMin_) / counts_.size(); }
  const std::vector<std::uint64_t>& counts() const { return counts_; }
  std::uint64_t total() const { return total_; }      // voxels in the bins
  std::uint64_t padding() const { return padding_; }  // padding voxels, in no bin
  // log(1 + count) / log(1 + largest count), in [0, 1]: the display scale, where the few
  // contrast voxels would vanish beside the air and soft-tissue peaks on a linear one.
  std::vector<float> logScaled() const;

 private:
  double huMin_, huMax_;
  std::vector<std::uint64_t> counts_;
  std::uint64_t total_ = 0, padding_ = 0;
};

}  // namespace cardio
