#include "render/CardiacScene.h"

#include <vtkGPUVolumeRayCastMapper.h>
#include <vtkImageData.h>
#include <vtkRenderer.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>

#include <algorithm>
#include <stdexcept>

#include "io/VtkImageConversion.h"
#include "render/CameraSetup.h"
#include "render/VtkVolumeProperty.h"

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

CardiacScene::CardiacScene(const PhaseSeries& series, const TransferFunction& transferFunction)
    : rrIntervalMs_(series.rrIntervalMs()) {
  if (series.empty()) throw std::invalid_argument("cardiac scene: the series has no phases");
  for (std::size_t k = 0; k < series.size(); ++k) {
    phases_.push_back(toVtkImage(series.phase(k).volume));
    phasePercent_.push_back(series.phase(k).rrPercent);
  }
  locateHeart(series);
  mapper_ = vtkSmartPointer<vtkGPUVolumeRayCastMapper>::New();
  mapper_->SetInputData(phases_[0]);
  // Jittered ray starts (RENDERING.md) instead of the wood-grain rings of a fixed start.
  mapper_->SetUseJittering(1);
  volume_ = vtkSmartPointer<vtkVolume>::New();
  volume_->SetMapper(mapper_);
  setTransferFunction(transferFunction);
  renderer_ = vtkSmartPointer<vtkRenderer>::New();
  renderer_->AddVolume(volume_);
  renderer_->GradientBackgroundOn();
  renderer_->SetBackground(0.01, 0.01, 0.02);
  renderer_->SetBackground2(0.08, 0.09, 0.13);
  resetCamera();
}

CardiacScene::~CardiacScene() = default;

vtkRenderer* CardiacScene::renderer() const { return renderer_; }

vtkVolume* CardiacScene::volume() const { return volume_; }

void CardiacScene::showPhase(std::size_t k) {
  if (k >= phases_.size())
    throw std::out_of_range("cardiac scene: phase " + std::to_string(k) + " of " +
                            std::to_string(phases_.size()));
  if (k == shown_) return;
  mapper_->SetInputData(phases_[k]);
  shown_ = k;
}

void CardiacScene::locateHeart(const PhaseSeries& series) {
  const VolumeGeometry& g = series.geometry();
  const BloodPool pool(series);
  // Crop: nearly all the blood pool, plus a margin for the myocardium and epicardial fat.
  const std::array<double, 6> crop = pool.box(0.02);
  constexpr double marginMm = 8.0;
  for (int a = 0; a < 3; ++a) {
    heartCrop_[2 * a] = g.origin[a] + g.spacing[a] * crop[2 * a] - marginMm;
    heartCrop_[2 * a + 1] = g.origin[a] + g.spacing[a] * crop[2 * a + 1] + marginMm;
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
  mapper_->SetCropping(crop);
  mapper_->SetCroppingRegionPlanes(heartCrop_.data());
  mapper_->SetCroppingRegionFlagsToSubVolume();
}

void CardiacScene::setTransferFunction(const TransferFunction& transferFunction) {
  volume_->SetProperty(makeVolumeProperty(transferFunction));
  setShading(shading_);
}

void CardiacScene::setShading(bool shading) {
  shading_ = shading;
  vtkVolumeProperty* property = volume_->GetProperty();
  property->SetShade(shading);
  property->SetAmbient(0.3);
  property->SetDiffuse(0.7);
  property->SetSpecular(0.2);
  property->SetSpecularPower(16.0);
}

void CardiacScene::resetCamera() {
  // The shared cardiac overview (LAO 30, caudal 20: CameraSetup's default), framed on the
  // heart's box instead of the whole field of view.
  VolumeGeometry heart;
  heart.dimensions = {2, 2, 2};
  for (int a = 0; a < 3; ++a) {
    heart.origin[a] = heartBounds_[2 * a];
    heart.spacing[a] = std::max(heartBounds_[2 * a + 1] - heartBounds_[2 * a], 1e-3);
  }
  ViewSpec view;
  setupCamera(renderer_->GetActiveCamera(), heart, view);
  double bounds[6];
  volume_->GetBounds(bounds);
  renderer_->ResetCameraClippingRange(bounds);
}

}  // namespace cardio
