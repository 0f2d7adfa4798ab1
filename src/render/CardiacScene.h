#pragma once
// The VTK scene of a beating heart: every phase of a PhaseSeries converted once to a
// vtkImageData, one vtkVolume whose mapper shows the current phase, and its renderer. Three
// renderers draw it, for comparison: HWRC (vtkCardiacRaycastMapper, the default), stock
// vtkGPUVolumeRayCastMapper ("vtk-gpu") and SOFTRC, the CPU raycaster, whose image is shown as a
// 2D actor over the background in the same renderer (the vtkVolume hidden meanwhile).
#include <vtkSmartPointer.h>

#include <array>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/PhaseSeries.h"
#include "core/raycast/VoiStepPolicy.h"
#include "core/raycast/TransferFunction.h"
#include "io/PresetLibrary.h"
#include "render/CameraSetup.h"

class vtkActor2D;
class vtkCallbackCommand;
class vtkCardiacRaycastMapper;
class vtkGPUVolumeRayCastMapper;
class vtkImageData;
class vtkObject;
class vtkRenderWindow;
class vtkRenderer;
class vtkVolume;

namespace cardio {

class SoftwareRaycaster;
class Volume;

enum class SceneMapper { Hwrc, VtkGpu, Softrc };

// "hwrc" | "vtk-gpu" | "softrc"; throws std::invalid_argument naming the bad value.
SceneMapper parseSceneMapper(const std::string& name);
std::string sceneMapperName(SceneMapper mapper);

class CardiacScene {
 public:
  // Throws std::invalid_argument when the series has no phases.
  explicit CardiacScene(const PhaseSeries& series, const TransferFunction& transferFunction =
                                                       transferFunctionPreset("cardiac"));
  // The same without a copy of the voxels: HWRC shares the series (paper 3.7: every phase
  // resident on the GPU once, bound per frame).
  explicit CardiacScene(
      std::shared_ptr<const PhaseSeries> series,
      const TransferFunction& transferFunction = transferFunctionPreset("cardiac"));
  ~CardiacScene();
  CardiacScene(const CardiacScene&) = delete;
  CardiacScene& operator=(const CardiacScene&) = delete;

  vtkRenderer* renderer() const;
  vtkVolume* volume() const;
  std::size_t phaseCount() const { return phases_.size(); }
  double phasePercent(std::size_t k) const { return phasePercent_.at(k); }
  double rrIntervalMs() const { return rrIntervalMs_; }

  // Makes phase k the one shown; throws std::out_of_range past the last phase. HWRC binds the
  // phase's resident texture (no upload); vtk-gpu swaps its input.
  void showPhase(std::size_t k);
  // The phase vtk-gpu and SOFTRC draw (the nearer one during showCardiacTime).
  std::size_t shownPhase() const { return shown_; }
  // Cardiac time as a fraction of R-R (wrapped into [0, 1)). With temporal interpolation HWRC
  // blends the two bracketing phases (SetCardiacTime); vtk-gpu and SOFTRC show the nearer
  // phase. Without it every renderer shows the last phase at or before the time, as
  // CineClock::phaseIndex does.
  void showCardiacTime(double fraction);
  // R-R fraction now shown: the phase's own position after showPhase.
  double cardiacTime() const { return cardiacTime_; }
  // Blend phases at cardiac times between them (default on); re-shows the current time.
  void setTemporalInterpolation(bool interpolate);
  bool temporalInterpolation() const { return interpolate_; }
  // HWRC's phase residency, e.g. "all 10 phases resident (budget: ...)".
  std::string phaseResidency() const;

  // Which renderer draws the volume (HWRC by default). Once HWRC has been found unusable
  // (hwrcProblem() non-empty), asking for it gives SOFTRC.
  void setMapper(SceneMapper mapper);
  SceneMapper mapper() const { return mapper_; }
  // The viewer's 'm' key: hwrc -> vtk-gpu -> softrc -> hwrc, past an unusable HWRC.
  void cycleMapper();
  // When HWRC cannot run in `window` (vtkCardiacRaycastMapper::IsSupported: GL 3.3 and its
  // program), records why and, if HWRC is the mapper, switches to SOFTRC and returns the message
  // to show; "" otherwise. Call once the window exists.
  std::string fallBackIfUnsupported(vtkRenderWindow* window);
  // After a frame: when HWRC drew nothing (its GetLastError), the same switch and message.
  std::string fallBackOnFrameError();
  // Why HWRC is not used ("" while it is usable).
  const std::string& hwrcProblem() const { return hwrcProblem_; }
  // Frames SOFTRC has raycast so far: it redraws only when the camera, phase, transfer function,
  // crop, jitter or viewport changed.
  int softrcRenderCount() const { return softrcRenders_; }

  // The optics of RENDERING.md: to HWRC as such, to vtk-gpu through makeVolumeProperty.
  void setTransferFunction(const TransferFunction& transferFunction);
  const TransferFunction& transferFunction() const { return transferFunction_; }
  // Gradient (Phong) shading on top, a display choice of the workstation: it shows the chamber
  // walls as surfaces but is outside the optics contract, so renderers are compared unshaded.
  // HWRC and vtk-gpu shade; SOFTRC has no shading.
  void setShading(bool shading);
  bool shading() const { return shading_; }
  // Dynamic multiresolution (paper 3.4) in HWRC and SOFTRC (vtk-gpu has none); none: off. HWRC
  // takes it as uniforms, so moving the VOI while the heart beats costs nothing.
  void setMultiresolution(const std::optional<VoiStepPolicy>& policy);
  const std::optional<VoiStepPolicy>& multiresolution() const { return multires_; }
  // The series shown (the MPR views reslice it at the cardiac time shown).
  const PhaseSeries& series() const { return *series_; }
  // The series' geometry (the VOI presets are boxes of it).
  const VolumeGeometry& geometry() const { return series_->geometry(); }
  // Jittered ray starts (RENDERING.md, on by default) in all three renderers.
  void setJitter(bool jitter);
  bool jitter() const { return jitter_; }
  // HWRC's ray-sampling step in voxels (RENDERING.md), the knob the ECG gating's step control
  // turns (paper 3.7); vtk-gpu and SOFTRC keep their own.
  void setSampleStep(double voxels);
  double sampleStep() const;
  // HWRC's render resolution per axis, (0, 1], drawn upscaled: the gating's second control,
  // where the largest step still misses the budget.
  void setRenderScale(double scale);
  double renderScale() const;
  // The default view: the heart from left anterior oblique 30, caudal 20 (CameraSetup),
  // filling most of the viewport; another `view` turns and zooms it the same way about the heart.
  void resetCamera(const ViewSpec& view = ViewSpec());

  // World box (xmin, xmax, ymin, ymax, zmin, zmax) the default view frames: the bulk of the
  // contrast-filled blood pool over the beat (all but 6 % at each end along each axis), or
  // the whole volume when there is no contrast blood.
  const std::array<double, 6>& heartBounds() const { return heartBounds_; }
  // Crops the volume to the heart's box (plus a margin, on voxel planes), hiding ribs, sternum
  // and spine.
  void setCropToHeart(bool crop);
  bool cropToHeart() const { return cropToHeart_; }

 private:
  static void onRenderStart(vtkObject* caller, unsigned long event, void* scene, void* data);
  void locateHeart(const PhaseSeries& series);
  void showVtkPhase(std::size_t k);
  void applyCropping();
  void forgetSoftrc();
  const SoftwareRaycaster& softrcOf(std::size_t k);
  void updateSoftrc();

  std::shared_ptr<const PhaseSeries> series_;  // HWRC's resident phases
  std::vector<vtkSmartPointer<vtkImageData>> phases_;
  std::vector<double> phasePercent_;
  double rrIntervalMs_ = 0.0;
  std::size_t shown_ = 0;
  double cardiacTime_ = 0.0;
  bool showingTime_ = false;  // the last call was showCardiacTime
  bool interpolate_ = true;
  std::array<double, 6> heartBounds_{};
  std::array<int, 6> heartCropIndex_{};  // voxel index box (ilo, ihi, jlo, jhi, klo, khi)
  bool cropToHeart_ = false;
  bool shading_ = false;
  bool jitter_ = true;
  std::optional<VoiStepPolicy> multires_;
  SceneMapper mapper_ = SceneMapper::Hwrc;
  std::string hwrcProblem_;
  TransferFunction transferFunction_;
  int transferRevision_ = 0;
  vtkSmartPointer<vtkCardiacRaycastMapper> hwrc_;
  vtkSmartPointer<vtkGPUVolumeRayCastMapper> vtkGpu_;
  vtkSmartPointer<vtkVolume> volume_;
  vtkSmartPointer<vtkRenderer> renderer_;
  // SOFTRC: per phase the (cropped) volume and its raycaster, built on first use; the image
  // shown and what it was raycast for.
  std::vector<std::unique_ptr<Volume>> softVolumes_;
  std::vector<std::unique_ptr<SoftwareRaycaster>> softRaycasters_;
  vtkSmartPointer<vtkImageData> softImage_;
  vtkSmartPointer<vtkActor2D> softActor_;
  vtkSmartPointer<vtkCallbackCommand> renderStart_;
  std::vector<double> softKey_;
  int softrcRenders_ = 0;
};

}  // namespace cardio
