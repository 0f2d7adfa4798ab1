#pragma once
// Where HWRC's volume sits: the affine map from continuous voxel index (0 at the first stored
// voxel) to world mm through the image's origin, spacing, direction matrix and extent and the
// vtkVolume's own matrix, and the index-space box the rays are clipped to (RENDERING.md). Cropping
// regions are cut per ray in data coordinates (shaders/cropping.glsl), not by this box.
#include <array>

class vtkImageData;
class vtkVolume;

namespace cardio {

class RaycastGeometry {
 public:
  using Matrix4 = std::array<double, 16>;  // row-major

  // `prop` may be null (then the data coordinates are the world coordinates).
  RaycastGeometry(vtkImageData* image, vtkVolume* prop);

  const Matrix4& indexToWorld() const { return indexToWorld_; }
  // Continuous voxel index -> data coordinates (without the prop's matrix).
  const Matrix4& indexToData() const { return indexToData_; }
  Matrix4 worldToIndex() const;
  const std::array<int, 3>& dimensions() const { return dimensions_; }
  double smallestSpacing() const { return smallestSpacing_; }
  // Axis-aligned bounds of the box of voxel centres in data coordinates (without the prop).
  static void dataBounds(vtkImageData* image, double bounds[6]);
  // The index box (core/raycast/RayCamera.h indexBox: [0, n-1], a one-voxel axis [-0.5, 0.5]).
  void box(double low[3], double high[3]) const;

 private:
  Matrix4 indexToWorld_;
  Matrix4 indexToData_;
  std::array<int, 3> dimensions_;
  double smallestSpacing_;
};

}  // namespace cardio
