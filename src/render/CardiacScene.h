#pragma once
// The VTK scene of a beating heart: every phase of a PhaseSeries converted once to a
// vtkImageData, one vtkVolume whose mapper shows the current phase, and its renderer.
// Showing phase k swaps the mapper's input (stock VTK then re-uploads the 3D texture: the
// 4D cost of paper 3.6 that our own mapper removes later).
#include <vtkSmartPointer.h>

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "core/PhaseSeries.h"
#include "core/TransferFunction.h"

class vtkGPUVolumeRayCastMapper;
class vtkImageData;
class vtkRenderer;
class vtkVolume;

namespace cardio {

class CardiacScene {
 public:
  // Throws std::invalid_argument when the series has no phases.
  explicit CardiacScene(const PhaseSeries& series, const TransferFunction& transferFunction =
                                                       TransferFunction::preset("cardiac"));
  ~CardiacScene();
  CardiacScene(const CardiacScene&) = delete;
  CardiacScene& operator=(const CardiacScene&) = delete;

  vtkRenderer* renderer() const;
  vtkVolume* volume() const;
  std::size_t phaseCount() const { return phases_.size(); }
  double phasePercent(std::size_t k) const { return phasePercent_.at(k); }
  double rrIntervalMs() const { return rrIntervalMs_; }

  // Makes phase k the mapper's input; throws std::out_of_range past the last phase.
  void showPhase(std::size_t k);
  std::size_t shownPhase() const { return shown_; }

  // The optics of makeVolumeProperty (RENDERING.md: emission-absorption, unshaded).
  void setTransferFunction(const TransferFunction& transferFunction);
  // Gradient (Phong) shading on top, a display choice of the workstation: it shows the chamber
  // walls as surfaces but is outside the optics contract, so renderers are compared unshaded.
  void setShading(bool shading);
  bool shading() const { return shading_; }
  // The default view: the heart from left anterior oblique 30, caudal 20 (CameraSetup),
  // filling most of the viewport.
  void resetCamera();

  // World box (xmin, xmax, ymin, ymax, zmin, zmax) the default view frames: the bulk of the
  // contrast-filled blood pool over the beat (all but 6 % at each end along each axis), or
  // the whole volume when there is no contrast blood.
  const std::array<double, 6>& heartBounds() const { return heartBounds_; }
  // Crops the volume to the heart's box (plus a margin), hiding ribs, sternum and spine.
  void setCropToHeart(bool crop);
  bool cropToHeart() const { return cropToHeart_; }

 private:
  void locateHeart(const PhaseSeries& series);

  std::vector<vtkSmartPointer<vtkImageData>> phases_;
  std::vector<double> phasePercent_;
  double rrIntervalMs_;
  std::size_t shown_ = 0;
  std::array<double, 6> heartBounds_{};
  std::array<double, 6> heartCrop_{};  // volume coordinates (origin + spacing * index)
  bool cropToHeart_ = false;
  bool shading_ = false;
  vtkSmartPointer<vtkGPUVolumeRayCastMapper> mapper_;
  vtkSmartPointer<vtkVolume> volume_;
  vtkSmartPointer<vtkRenderer> renderer_;
};

}  // namespace cardio
