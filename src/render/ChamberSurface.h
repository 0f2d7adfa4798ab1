#pragma once
// The segmented blood pool as a surface in the 3D view, one per phase: the 0.5 iso-surface of
// the chamber's partial-volume fractions (BloodPoolMask) by flying edges, in patient mm,
// smoothed by a windowed-sinc filter (which, unlike Laplacian smoothing, hardly shrinks the
// enclosed volume), with normals. One vtkActor shows the phase the cine shows; switching phase
// swaps its poly data, nothing is recomputed.
#include <vtkSmartPointer.h>

#include <cstddef>
#include <vector>

#include "core/analysis/BloodPoolSegmenter.h"
#include "core/VolumeGeometry.h"

class vtkActor;
class vtkPolyData;
class vtkPolyDataMapper;

namespace cardio {

class ChamberSurface {
 public:
  static constexpr int kSmoothingIterations = 15;
  static constexpr double kPassBand = 0.1;

  ChamberSurface();
  ~ChamberSurface();

  // One phase's surface, closed (the mask is padded with a layer of zeros). Builds on any
  // thread: it touches no GL.
  static vtkSmartPointer<vtkPolyData> build(const BloodPoolMask& mask,
                                            const VolumeGeometry& geometry);

  // The surfaces of every phase (index = phase); the actor shows phase 0 until showPhase.
  void setSurfaces(std::vector<vtkSmartPointer<vtkPolyData>> surfaces);
  std::size_t phaseCount() const { return surfaces_.size(); }
  vtkPolyData* surface(std::size_t phase) const;
  // Nothing happens when the phase is the one shown or no surfaces are set.
  void showPhase(std::size_t phase);
  std::size_t shownPhase() const { return shown_; }

  vtkActor* actor() const;
  void setVisible(bool visible);
  void setOpacity(double opacity);
  void setColor(double r, double g, double b);

 private:
  std::vector<vtkSmartPointer<vtkPolyData>> surfaces_;
  std::size_t shown_ = 0;
  vtkSmartPointer<vtkPolyDataMapper> mapper_;
  vtkSmartPointer<vtkActor> actor_;
};

}  // namespace cardio
