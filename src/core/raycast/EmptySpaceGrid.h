#pragma once
// The min/max block grid of RENDERING.md for empty-space skipping: 8^3-voxel blocks, block b
// covering index positions [8b, 8b + 8] on each axis, its HU range taken over voxels
// [8b - 1, 8b + 9] (a one-voxel apron) so that every trilinear sample within one voxel of the
// block is inside the range. A block is empty when the transfer function gives zero opacity over
// that range; then every segment starting there with a step of at most one voxel is invisible.
#include <array>
#include <cstdint>
#include <vector>

#include "core/raycast/TransferFunction.h"
#include "core/Volume.h"

namespace cardio {

class EmptySpaceGrid {
 public:
  static constexpr int kBlockSize = 8;

  explicit EmptySpaceGrid(const Volume& volume);

  // Marks blocks empty where tf.maxOpacity(min - huMargin, max + huMargin) == 0. Renderers that
  // read a bilinearly filtered PreIntegrationTable pass its bin width (huMax - huMin) /
  // (size - 1): filtering spreads a node's opacity over one bin each side.
  void classify(const TransferFunction& tf, double huMargin = 0.0);

  const std::array<int, 3>& blockCounts() const { return counts_; }
  std::size_t blockCount() const { return minimum_.size(); }
  // Raw arrays, block x fastest (as a 3D texture of blockCounts() texels).
  const std::vector<int16_t>& minimum() const { return minimum_; }
  const std::vector<int16_t>& maximum() const { return maximum_; }
  const std::vector<std::uint8_t>& emptyFlags() const { return empty_; }

  // Block holding continuous voxel coordinate (i, j, k), clamped to the grid.
  std::array<int, 3> blockOf(double i, double j, double k) const;
  std::size_t blockIndex(const std::array<int, 3>& b) const {
    return (static_cast<std::size_t>(b[2]) * counts_[1] + b[1]) * counts_[0] + b[0];
  }
  bool isEmpty(double i, double j, double k) const { return empty_[blockIndex(blockOf(i, j, k))]; }

 private:
  std::array<int, 3> counts_;
  std::vector<int16_t> minimum_, maximum_;
  std::vector<std::uint8_t> empty_;
};

}  // namespace cardio
