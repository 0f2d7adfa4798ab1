#pragma once
// SOFTRC: the CPU raycaster of RENDERING.md (paper 3.2-3.3, eq. 6-8): trilinear samples in index
// space, pre-integrated (front, back) segments, front-to-back compositing with early ray
// termination, jittered ray start, min/max-block empty-space skipping, MIP and MinIP (the exact
// extreme of the trilinear field along each ray, core/mpr/LineExtreme, whatever the step), VTK's
// cropping regions (cut per ray, as HWRC's shaders/cropping.glsl does), dynamic multiresolution
// (paper 3.4, as HWRC's shaders/multiresolution.glsl). It is the
// fallback renderer and, in double precision at 1/16 voxel, the converged reference that every
// other renderer is measured against.
#include <optional>
#include <string>
#include <vector>

#include "core/raycast/CroppingRegions.h"
#include "core/raycast/RaycastDefaults.h"
#include "core/raycast/EmptySpaceGrid.h"
#include "core/raycast/PreIntegrationTable.h"
#include "core/raycast/RayCamera.h"
#include "core/raycast/RgbaImage.h"
#include "core/raycast/TransferFunction.h"
#include "core/Volume.h"
#include "core/raycast/VoiStepPolicy.h"

namespace cardio {

enum class BlendMode { Composite, Mip, MinIp };
enum class Precision { Float, Double };

// "composite" | "mip" | "minip"; throws std::invalid_argument naming the bad value.
BlendMode parseBlendMode(const std::string& name);
std::string blendModeName(BlendMode mode);

struct RaycastSettings {
  double stepVoxels = kDefaultStepVoxels;  // in voxels of the smallest spacing
  Precision precision = Precision::Float;
  double earlyTermination = kDefaultEarlyTermination;  // stop a ray once its opacity reaches this
  bool jitter = true;
  bool emptySpaceSkipping = true;
  BlendMode blend = BlendMode::Composite;
  Rgb background{0.0, 0.0, 0.0};
  // Window depth in [0, 1] per pixel (row 0 at the bottom) of opaque geometry drawn before the
  // volume; rays stop there. Empty for none; 1.0 where nothing was drawn.
  std::vector<float> depth;
  // vtkVolumeMapper's cropping (planes in the volume's data coordinates, which are SOFTRC's world
  // coordinates, and the 27 region flags); none: no cropping. Each kept piece of a ray restarts
  // the sample schedule at its entry, like HWRC.
  std::optional<CroppingRegions> cropping;
  // Dynamic multiresolution (paper 3.4, core/raycast/VoiStepPolicy): the VOI in world mm, n and the
  // context's adjustment; none: every small step. Composite only (MIP / MinIP take the exact
  // extreme along the whole ray).
  std::optional<VoiStepPolicy> multires;
  int threads = 0;  // 0: std::thread::hardware_concurrency()

  // Double precision, 1/16 voxel, no early termination, no jitter, no skipping.
  static RaycastSettings reference();
};

// Range of the pre-integration table the raycaster builds from its transfer function.
struct PreIntegrationRange {
  int size = kPreIntegrationSize;
  double huMin = -1024.0;
  double huMax = 3071.0;
};

class SoftwareRaycaster {
 public:
  // Keeps a reference to `volume` (it must outlive the raycaster); builds the table and the
  // empty-space grid once. Throws std::invalid_argument on an unusable geometry or table range.
  SoftwareRaycaster(const Volume& volume, const TransferFunction& tf,
                    const PreIntegrationRange& range = {});

  // A camera.width() x camera.height() image. Throws std::invalid_argument on bad settings.
  RgbaImage render(const RayCamera& camera, const RaycastSettings& settings) const;

  const PreIntegrationTable& table() const { return table_; }
  const EmptySpaceGrid& grid() const { return grid_; }

 private:
  template <typename Real>
  void renderTiles(const RayCamera& camera, const RaycastSettings& settings,
                   RgbaImage& image) const;

  const Volume& volume_;
  TransferFunction tf_;
  PreIntegrationTable table_;
  EmptySpaceGrid grid_;
  std::vector<float> tau_, colour_;  // the table's channels, split for cache locality
  double invisibleBelow_;            // table coordinate below which segments are invisible
};

}  // namespace cardio
