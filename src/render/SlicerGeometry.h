#pragma once
// 3DTM's proxy geometry (paper ref. [23]): the polygons where planes perpendicular to the view
// direction cut the volume box, computed on the CPU every frame and handed to the GL as
// triangles, farthest plane first so that back-to-front blending composites them in order.
#include <array>
#include <vector>

namespace cardio {

class SlicerGeometry {
 public:
  using Point = std::array<double, 3>;

  // `corners`: the box's 8 world corners, corner c = (c & 1 ? high x : low x, c & 2 ? .., c & 4
  // ? ..) of an affine image of an axis-aligned box. Planes are dot(x - eye, view) = k * spacing
  // for every integer k whose plane meets the box; `view` need not be unit length. Throws
  // std::invalid_argument for a non-positive spacing or a zero view direction.
  SlicerGeometry(const std::array<Point, 8>& corners, const Point& eye, const Point& view,
                 double spacing);

  // The box's 6 faces as 12 triangles (x, y, z per vertex): they give every ray that crosses
  // the box between two planes (grazing an edge or a corner) a fragment of its own.
  static std::vector<float> boxFaces(const std::array<Point, 8>& corners);

  // x, y, z of each triangle vertex, the farthest plane's triangles first.
  const std::vector<float>& triangles() const { return triangles_; }
  int vertexCount() const { return static_cast<int>(triangles_.size() / 3); }
  int planeCount() const { return planes_; }

 private:
  void addPlane(const std::array<Point, 8>& corners, const Point& eye, double distance);

  Point view_;  // unit
  std::vector<float> triangles_;
  int planes_ = 0;
};

}  // namespace cardio
