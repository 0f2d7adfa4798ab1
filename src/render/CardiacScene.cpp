#include "render/CardiacScene.h"

#include <vtkActor2D.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkGPUVolumeRayCastMapper.h>
#include <vtkImageData.h>
#include <vtkImageMapper.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "io/volume/VtkImageConversion.h"
#include "render/CameraSetup.h"
#include "render/SoftwareRaycaster.h"
#include "render/VtkVolumeProperty.h"
#include "render/vtkCardiacRaycastMapper.h"

namespace cardio {
namespace {

// Where the contrast-filled blood pool (chambers, great vessels) lies over the beat: per-axis
// counts of the voxels of contrast-blood HU whose six neighbours are blood too, so that the
// partial-volume shells round bone do not count.
struct BloodPool {
  std::array<std::vector<long>, 3> histogram;
  long count = 0;

  explicit BloodPool(const PhaseSeries& series) {
    constexpr int huLo = 200, huHi = 600;  // contrast blood; myocardium ~100, bone 650 and up
    const auto& d = series.geometry().dimensions;
    for (int a = 0; a < 3; ++a) histogram[a].assign(d[a], 0);
    for (std::size_t p = 0; p < series.size(); ++p) {
      const Volume& v = series.phase(p).volume;
      auto blood = [&](int i, int j, int k) {
        const int16_t hu = v.at(i, j, k);
        return hu >= huLo && hu <= huHi;
      };
      for (int k = 1; k + 1 < d[2]; ++k)
        for (int j = 1; j + 1 < d[1]; ++j)
          for (int i = 1; i + 1 < d[0]; ++i)
            if (blood(i, j, k) && blood(i - 1, j, k) && blood(i + 1, j, k) && blood(i, j - 1, k) &&
                blood(i, j + 1, k) && blood(i, j, k - 1) && blood(i, j, k + 1)) {
              ++histogram[0][i];
              ++histogram[1][j];
              ++histogram[2][k];
              ++count;
            }
    }
  }

  // Index-space box between the `tail` and 1 - `tail` quantiles along each axis; the whole
  // grid when there is (next to) no contrast blood.
  std::array<double, 6> box(double tail) const {
    std::array<double, 6> b{};
    for (int a = 0; a < 3; ++a) {
      const int n = static_cast<int>(histogram[a].size());
      int lo = 0, hi = n - 1;
      if (count >= 27) {
        long below = 0;
        lo = -1;
        for (int i = 0; i < n; ++i) {
          below += histogram[a][i];
          if (lo < 0 && below > tail * count) lo = i;
          if (below <= (1.0 - tail) * count) hi = i + 1;
        }
        hi = std::max(lo, std::min(hi, n - 1));
      }
      b[2 * a] = lo;
      b[2 * a + 1] = hi;
    }
    return b;
  }
};

}  // namespace

SceneMapper parseSceneMapper(const std::string& name) {
  for (SceneMapper m : {SceneMapper::Hwrc, SceneMapper::VtkGpu, SceneMapper::Softrc})
    if (name == sceneMapperName(m)) return m;
  throw std::invalid_argument("unknown mapper '" + name + "' (known: hwrc, vtk-gpu, softrc)");
}

std::string sceneMapperName(SceneMapper mapper) {
  switch (mapper) {
    case SceneMapper::Hwrc:
      return "hwrc";
    case SceneMapper::VtkGpu:
      return "vtk-gpu";
    case SceneMapper::Softrc:
      return "softrc";
  }
  return "";
}

CardiacScene::CardiacScene(const PhaseSeries& series, const TransferFunction& transferFunction)
    : CardiacScene(std::make_shared<const PhaseSeries>(series), transferFunction) {}

CardiacScene::CardiacScene(std::shared_ptr<const PhaseSeries> shared,
                           const TransferFunction& transferFunction)
    : series_(std::move(shared)), transferFunction_(transferFunction) {
  if (!series_ || series_->empty())
    throw std::invalid_argument("cardiac scene: the series has no phases");
  const PhaseSeries& series = *series_;
  rrIntervalMs_ = series.rrIntervalMs();
  for (std::size_t k = 0; k < series.size(); ++k) {
    phases_.push_back(toVtkImage(series.phase(k).volume));
    phasePercent_.push_back(series.phase(k).rrPercent);
  }
  softVolumes_.resize(phases_.size());
  softRaycasters_.resize(phases_.size());
  locateHeart(series);
  hwrc_ = vtkSmartPointer<vtkCardiacRaycastMapper>::New();
  // Every phase uploaded once, then bound per frame (paper 3.7).
  hwrc_->SetPhaseSeries(series_);
  cardiacTime_ = phasePercent_[0] / 100.0;
  vtkGpu_ = vtkSmartPointer<vtkGPUVolumeRayCastMapper>::New();
  vtkGpu_->SetInputData(phases_[0]);
  volume_ = vtkSmartPointer<vtkVolume>::New();
  volume_->SetMapper(hwrc_);
  setTransferFunction(transferFunction);
  // Jittered ray starts (RENDERING.md) instead of the wood-grain rings of a fixed start.
  setJitter(true);
  renderer_ = vtkSmartPointer<vtkRenderer>::New();
  renderer_->AddVolume(volume_);
  renderer_->GradientBackgroundOn();
  renderer_->SetBackground(0.01, 0.01, 0.02);
  renderer_->SetBackground2(0.08, 0.09, 0.13);

  // SOFTRC's image: straight (not premultiplied) 8-bit RGBA, blended over the background.
  softImage_ = vtkSmartPointer<vtkImageData>::New();
  auto imageMapper = vtkSmartPointer<vtkImageMapper>::New();
  imageMapper->SetInputData(softImage_);
  imageMapper->SetColorWindow(255.0);
  imageMapper->SetColorLevel(127.5);
  softActor_ = vtkSmartPointer<vtkActor2D>::New();
  softActor_->SetMapper(imageMapper);
  softActor_->SetVisibility(false);
  renderer_->AddActor2D(softActor_);
  // SOFTRC raycasts just before the renderer draws, when it knows the viewport size.
  renderStart_ = vtkSmartPointer<vtkCallbackCommand>::New();
  renderStart_->SetCallback(onRenderStart);
  renderStart_->SetClientData(this);
  renderer_->AddObserver(vtkCommand::StartEvent, renderStart_);
  resetCamera();
}

CardiacScene::~CardiacScene() { renderer_->RemoveObserver(renderStart_); }

vtkRenderer* CardiacScene::renderer() const { return renderer_; }

vtkVolume* CardiacScene::volume() const { return volume_; }

void CardiacScene::showPhase(std::size_t k) {
  if (k >= phases_.size())
    throw std::out_of_range("cardiac scene: phase " + std::to_string(k) + " of " +
                            std::to_string(phases_.size()));
  showingTime_ = false;
  cardiacTime_ = phasePercent_[k] / 100.0;
  hwrc_->SetPhase(static_cast<int>(k));
  showVtkPhase(k);
}

void CardiacScene::showCardiacTime(double fraction) {
  if (!std::isfinite(fraction))
    throw std::invalid_argument("cardiac scene: cardiac time is not a number");
  fraction -= std::floor(fraction);
  const PhaseSeries::Bracket b = series_->bracket(fraction);
  showingTime_ = true;
  cardiacTime_ = fraction;
  hwrc_->SetTemporalInterpolation(interpolate_);
  hwrc_->SetCardiacTime(fraction);
  showVtkPhase(interpolate_ && b.weight >= 0.5 ? b.second : b.first);
}

void CardiacScene::setTemporalInterpolation(bool interpolate) {
  interpolate_ = interpolate;
  hwrc_->SetTemporalInterpolation(interpolate);
  if (showingTime_) showCardiacTime(cardiacTime_);
}

std::string CardiacScene::phaseResidency() const { return hwrc_->GetPhaseResidency(); }

void CardiacScene::showVtkPhase(std::size_t k) {
  if (k == shown_) return;
  shown_ = k;
  if (mapper_ == SceneMapper::VtkGpu) vtkGpu_->SetInputData(phases_[k]);
}

void CardiacScene::setMapper(SceneMapper mapper) {
  if (mapper == SceneMapper::Hwrc && !hwrcProblem_.empty()) mapper = SceneMapper::Softrc;
  mapper_ = mapper;
  if (mapper == SceneMapper::Hwrc) {
    volume_->SetMapper(hwrc_);
  } else if (mapper == SceneMapper::VtkGpu) {
    vtkGpu_->SetInputData(phases_[shown_]);
    volume_->SetMapper(vtkGpu_);
  }
  volume_->SetVisibility(mapper != SceneMapper::Softrc);
  softActor_->SetVisibility(mapper == SceneMapper::Softrc);
}

void CardiacScene::cycleMapper() {
  switch (mapper_) {
    case SceneMapper::Hwrc:
      setMapper(SceneMapper::VtkGpu);
      break;
    case SceneMapper::VtkGpu:
      setMapper(SceneMapper::Softrc);
      break;
    case SceneMapper::Softrc:
      setMapper(hwrcProblem_.empty() ? SceneMapper::Hwrc : SceneMapper::VtkGpu);
      break;
  }
}

std::string CardiacScene::fallBackIfUnsupported(vtkRenderWindow* window) {
  if (vtkCardiacRaycastMapper::IsSupported(window)) return "";
  int major = 0, minor = 0;
  if (auto* gl = vtkOpenGLRenderWindow::SafeDownCast(window)) gl->GetOpenGLVersion(major, minor);
  std::string why = "this GL is " + std::to_string(major) + "." + std::to_string(minor);
  if (!hwrc_->GetLastError().empty()) why += ": " + hwrc_->GetLastError();
  hwrcProblem_ = "hwrc needs OpenGL 3.3 with GLSL 3.30 and 3D textures (" + why + ")";
  if (mapper_ != SceneMapper::Hwrc) return "";
  setMapper(SceneMapper::Softrc);
  return hwrcProblem_ + ": using softrc";
}

std::string CardiacScene::fallBackOnFrameError() {
  if (mapper_ != SceneMapper::Hwrc || hwrc_->GetLastError().empty()) return "";
  hwrcProblem_ =
      "hwrc needs OpenGL 3.3 with GLSL 3.30 and 3D textures (" + hwrc_->GetLastError() + ")";
  setMapper(SceneMapper::Softrc);
  return hwrcProblem_ + ": using softrc";
}

void CardiacScene::locateHeart(const PhaseSeries& series) {
  const VolumeGeometry& g = series.geometry();
  const BloodPool pool(series);
  // Crop: nearly all the blood pool, plus a margin for the myocardium and epicardial fat.
  const std::array<double, 6> crop = pool.box(0.02);
  constexpr double marginMm = 8.0;
  // Whole voxels, so that SOFTRC's cropped copy and the mappers' planes cut the same grid.
  for (int a = 0; a < 3; ++a) {
    const int margin = static_cast<int>(std::ceil(marginMm / g.spacing[a]));
    heartCropIndex_[2 * a] = std::max(0, static_cast<int>(crop[2 * a]) - margin);
    heartCropIndex_[2 * a + 1] =
        std::min(g.dimensions[a] - 1, static_cast<int>(crop[2 * a + 1]) + margin);
  }
  // Framing: the bulk of it, without the long tails of the descending aorta and the cavae.
  const std::array<double, 6> frame = pool.box(0.06);
  heartBounds_ = {1e300, -1e300, 1e300, -1e300, 1e300, -1e300};
  for (int corner = 0; corner < 8; ++corner) {
    const Vec3 ijk{frame[corner & 1], frame[2 + ((corner >> 1) & 1)],
                   frame[4 + ((corner >> 2) & 1)]};
    const Vec3 w = g.voxelToWorld(ijk);
    for (int a = 0; a < 3; ++a) {
      heartBounds_[2 * a] = std::min(heartBounds_[2 * a], w[a]);
      heartBounds_[2 * a + 1] = std::max(heartBounds_[2 * a + 1], w[a]);
    }
  }
}

void CardiacScene::setCropToHeart(bool crop) {
  cropToHeart_ = crop;
  applyCropping();
  forgetSoftrc();
}

void CardiacScene::applyCropping() {
  // vtkVolumeMapper's planes are in data coordinates: the voxel box's corners through the
  // direction matrix (the same box for the axis-aligned directions scanners write).
  const VolumeGeometry& g = series_->geometry();
  double planes[6] = {1e300, -1e300, 1e300, -1e300, 1e300, -1e300};
  for (int corner = 0; corner < 8; ++corner) {
    const Vec3 p = g.voxelToWorld({double(heartCropIndex_[corner & 1]),
                                   double(heartCropIndex_[2 + ((corner >> 1) & 1)]),
                                   double(heartCropIndex_[4 + ((corner >> 2) & 1)])});
    for (int a = 0; a < 3; ++a) {
      planes[2 * a] = std::min(planes[2 * a], p[a]);
      planes[2 * a + 1] = std::max(planes[2 * a + 1], p[a]);
    }
  }
  for (vtkVolumeMapper* m :
       {static_cast<vtkVolumeMapper*>(hwrc_), static_cast<vtkVolumeMapper*>(vtkGpu_)}) {
    m->SetCropping(cropToHeart_);
    m->SetCroppingRegionPlanes(planes);
    m->SetCroppingRegionFlagsToSubVolume();
  }
}

void CardiacScene::setTransferFunction(const TransferFunction& transferFunction) {
  transferFunction_ = transferFunction;
  ++transferRevision_;
  hwrc_->SetTransferFunction(transferFunction);
  volume_->SetProperty(makeVolumeProperty(transferFunction));
  setShading(shading_);
  forgetSoftrc();
}

void CardiacScene::setShading(bool shading) {
  shading_ = shading;
  vtkVolumeProperty* property = volume_->GetProperty();
  property->SetShade(shading);
  property->SetAmbient(0.3);
  property->SetDiffuse(0.7);
  property->SetSpecular(0.2);
  property->SetSpecularPower(16.0);
  hwrc_->SetShading(shading);
}

void CardiacScene::setJitter(bool jitter) {
  jitter_ = jitter;
  hwrc_->SetJitter(jitter);
  vtkGpu_->SetUseJittering(jitter);
}

void CardiacScene::setSampleStep(double voxels) { hwrc_->SetSampleStep(voxels); }

double CardiacScene::sampleStep() const { return hwrc_->GetSampleStep(); }

void CardiacScene::setRenderScale(double scale) { hwrc_->SetRenderScale(scale); }

double CardiacScene::renderScale() const { return hwrc_->GetRenderScale(); }

void CardiacScene::setMultiresolution(const std::optional<VoiStepPolicy>& policy) {
  multires_ = policy;
  hwrc_->SetMultiresolution(policy);
  softKey_.clear();  // SOFTRC raycasts the next frame again
}

void CardiacScene::forgetSoftrc() {
  for (auto& raycaster : softRaycasters_) raycaster.reset();
  for (auto& volume : softVolumes_) volume.reset();
  softKey_.clear();
}

const SoftwareRaycaster& CardiacScene::softrcOf(std::size_t k) {
  if (softRaycasters_[k]) return *softRaycasters_[k];
  Volume phase = fromVtkImage(phases_[k], "cardiac scene phase " + std::to_string(k));
  if (cropToHeart_) {
    // The cropped box as a volume of its own: what the mappers' cropping planes leave.
    const std::array<int, 6>& c = heartCropIndex_;
    VolumeGeometry g = phase.geometry();
    for (int a = 0; a < 3; ++a) g.dimensions[a] = c[2 * a + 1] - c[2 * a] + 1;
    g.origin = phase.geometry().voxelToWorld({double(c[0]), double(c[2]), double(c[4])});
    Volume cropped(g);
    for (int z = 0; z < g.dimensions[2]; ++z)
      for (int y = 0; y < g.dimensions[1]; ++y)
        for (int x = 0; x < g.dimensions[0]; ++x)
          cropped.at(x, y, z) = phase.at(x + c[0], y + c[2], z + c[4]);
    phase = std::move(cropped);
  }
  softVolumes_[k] = std::make_unique<Volume>(std::move(phase));
  softRaycasters_[k] = std::make_unique<SoftwareRaycaster>(*softVolumes_[k], transferFunction_);
  return *softRaycasters_[k];
}

void CardiacScene::onRenderStart(vtkObject*, unsigned long, void* scene, void*) {
  static_cast<CardiacScene*>(scene)->updateSoftrc();
}

void CardiacScene::updateSoftrc() {
  if (mapper_ != SceneMapper::Softrc) return;
  const int* size = renderer_->GetSize();
  const int width = size[0], height = size[1];
  if (width <= 0 || height <= 0) return;
  vtkCamera* camera = renderer_->GetActiveCamera();
  // The near plane must not cut the volume: with the vtkVolume hidden nothing else resets it.
  double bounds[6];
  volume_->GetBounds(bounds);
  renderer_->ResetCameraClippingRange(bounds);
  std::vector<double> key{double(width),
                          double(height),
                          double(shown_),
                          double(transferRevision_),
                          double(cropToHeart_),
                          double(jitter_),
                          camera->GetViewAngle(),
                          camera->GetParallelScale(),
                          double(camera->GetParallelProjection())};
  for (const double* v : {camera->GetPosition(), camera->GetFocalPoint(), camera->GetViewUp()})
    key.insert(key.end(), v, v + 3);
  // Rounding noise in the camera (vtkWindowToImageFilter saves and restores it) is no change.
  const bool same = key.size() == softKey_.size() &&
                    std::equal(key.begin(), key.end(), softKey_.begin(), [](double a, double b) {
                      return std::abs(a - b) <= 1e-6 * (1.0 + std::abs(a) + std::abs(b));
                    });
  if (same) return;
  softKey_ = key;

  RaycastSettings settings;
  settings.jitter = jitter_;
  settings.multires = multires_;
  const RgbaImage image = softrcOf(shown_).render(rayCamera(camera, width, height), settings);
  ++softrcRenders_;
  // Over black, SOFTRC's colour is the premultiplied one: divided by alpha, GL's src-alpha
  // blending composites it over the gradient background.
  softImage_->SetDimensions(width, height, 1);
  softImage_->AllocateScalars(VTK_UNSIGNED_CHAR, 4);
  auto* out = static_cast<unsigned char*>(softImage_->GetScalarPointer());
  auto byte = [](double v) {
    return static_cast<unsigned char>(std::lround(255.0 * std::clamp(v, 0.0, 1.0)));
  };
  for (std::size_t p = 0; p < image.pixelCount(); ++p) {
    const float* rgba = &image.rgba()[4 * p];
    const double alpha = rgba[3];
    for (int ch = 0; ch < 3; ++ch) out[4 * p + ch] = byte(alpha > 0 ? rgba[ch] / alpha : 0.0);
    out[4 * p + 3] = byte(alpha);
  }
  softImage_->Modified();
}

void CardiacScene::resetCamera(const ViewSpec& view) {
  // The shared cardiac overview (LAO 30, caudal 20: CameraSetup's default), framed on the
  // heart's box instead of the whole field of view.
  VolumeGeometry heart;
  heart.dimensions = {2, 2, 2};
  for (int a = 0; a < 3; ++a) {
    heart.origin[a] = heartBounds_[2 * a];
    heart.spacing[a] = std::max(heartBounds_[2 * a + 1] - heartBounds_[2 * a], 1e-3);
  }
  setupCamera(renderer_->GetActiveCamera(), heart, view);
  double bounds[6];
  volume_->GetBounds(bounds);
  renderer_->ResetCameraClippingRange(bounds);
}

}  // namespace cardio
