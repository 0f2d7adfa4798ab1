#pragma once
// The pre-integrated transfer function (Engel et al. 2001) the paper's raycaster samples with
// two consecutive values (3.3 iii). Built in O(n^2) from integral functions (Lum et al. 2004):
// for a front/back pair it stores the segment's mean extinction and its extinction-weighted mean
// colour, both independent of the step length, so alpha = 1 - exp(-tau * step) is exact opacity
// correction for whatever step the renderer takes (eq. 6-8 with alpha_j for that step).
#include <vector>

#include "core/raycast/TransferFunction.h"

namespace cardio {

class PreIntegrationTable {
 public:
  PreIntegrationTable(const TransferFunction& tf, int size, double huMin, double huMax);

  int size() const { return size_; }
  double huMin() const { return huMin_; }
  double huMax() const { return huMax_; }
  // RGBA floats, row = back sample, column = front sample: rgb mean colour, a mean tau (1/mm).
  const std::vector<float>& texels() const { return texels_; }

  struct Segment {
    Rgb color;  // premultiplied by alpha
    double alpha;
  };
  // Exact-on-the-grid segment integral for front/back HU over `stepMm` (bilinear between nodes).
  Segment segment(double huFront, double huBack, double stepMm) const;

 private:
  int size_;
  double huMin_, huMax_;
  std::vector<float> texels_;
};

}  // namespace cardio
