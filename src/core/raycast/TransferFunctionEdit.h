#pragma once
// The edits the transfer-function editor makes, on a copy of a TransferFunction, keeping its
// invariants: nodes strictly increasing in HU, opacity in [0, 1], colour components in [0, 1],
// and at least one opacity point and one colour stop (the preset format requires both lists
// non-empty). Points are addressed by their index in HU order; a moved point stays between its
// neighbours (its HU is clamped to kMinGapHu inside them), so the index a drag holds stays
// valid while the user drags.
#include <cstddef>

#include "core/raycast/TransferFunction.h"

namespace cardio {

class TransferFunctionEdit {
 public:
  static constexpr double kMinGapHu = 1.0;

  explicit TransferFunctionEdit(const TransferFunction& tf) : tf_(tf) {}
  const TransferFunction& transferFunction() const { return tf_; }

  // Opacity points. add returns the new point's index; a point already at that HU is replaced.
  // Opacity is clamped to [0, 1]; a non-finite HU or opacity throws std::invalid_argument.
  std::size_t addOpacityPoint(double hu, double opacity);
  // Returns the HU the point ended at (clamped between its neighbours).
  double moveOpacityPoint(std::size_t index, double hu, double opacity);
  // False (nothing removed) for the last remaining point; std::out_of_range past the end.
  bool removeOpacityPoint(std::size_t index);

  // Colour stops, the same way; components are clamped to [0, 1].
  std::size_t addColorStop(double hu, const Rgb& rgb);
  double moveColorStop(std::size_t index, double hu);
  void recolorStop(std::size_t index, const Rgb& rgb);
  bool removeColorStop(std::size_t index);

 private:
  using Nodes = std::vector<TransferFunction::Node>;
  static double clampBetween(const Nodes& nodes, std::size_t index, double hu);
  static std::size_t indexOf(const Nodes& nodes, double hu);

  TransferFunction tf_;
};

}  // namespace cardio
