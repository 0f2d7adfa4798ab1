#pragma once
// One rendering of one volume by any of cardio4d's mappers, off screen, read back as linear
// float RGBA, with the same camera (CameraSetup) and background for all of them, and its wall
// time: the `render` command, the cross-validation tests and the benchmark all go through here.
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/PhaseSeries.h"
#include "core/raycast/RaycastDefaults.h"
#include "core/raycast/RgbaImage.h"
#include "core/raycast/TransferFunction.h"
#include "core/Volume.h"
#include "core/raycast/VoiStepPolicy.h"
#include "render/CameraSetup.h"
#include "render/SoftwareRaycaster.h"
#include "render/StereoCamera.h"

class vtkVolumeMapper;

namespace cardio {

struct RenderRequest {
  std::string mapper = "softrc";     // a key of mapperTable()
  double step = kDefaultStepVoxels;  // voxels of the smallest spacing
  int width = 400, height = 400;
  ViewSpec view;
  BlendMode blend = BlendMode::Composite;
  Rgb background{0.0, 0.0, 0.0};
  double earlyTermination = kDefaultEarlyTermination;
  bool jitter = true;
  int repeats = 1;  // timed renders; the reported time is their median
  // hwrc: render resolution per axis, (0, 1], drawn upscaled (the gating's resolution control);
  // the other mappers refuse anything but 1.
  double renderScale = 1.0;
  // Cardiac time as a fraction of R-R for renderSeries (instead of its phase): hwrc blends the
  // bracketing phases (SetPhaseSeries + SetCardiacTime), the others draw the nearer phase.
  std::optional<double> cardiacTime;
  // Dynamic multiresolution (paper 3.4) for hwrc and softrc; the other mappers refuse it.
  std::optional<VoiStepPolicy> multires;
  // Both eyes of this rig (render/StereoCamera) instead of the mono camera, one after the other
  // with one mapper, so its textures and skip grid serve both: the result's image is the left
  // eye, rightEye the right one, milliseconds the median of a whole pair. Each eye is
  // width x height, for a display of that aspect.
  std::optional<StereoSettings> stereo;
};

struct RenderResult {
  RgbaImage image;
  double milliseconds = 0.0;  // median wall time of one render (set-up and uploads excluded)
  double step = 0.0;          // the step actually used, voxels
  RgbaImage rightEye;         // the right eye when the request asked for stereo
  int volumeUploads = -1;     // hwrc, 3dtm: the mapper's 3D texture uploads in all (else -1)
};

// The cameras a request renders through: the mono camera, or the left and right eye.
std::vector<vtkSmartPointer<vtkCamera>> requestCameras(const VolumeGeometry& geometry,
                                                       const RenderRequest& request);

using MapperFunction =
    std::function<RenderResult(const Volume&, const TransferFunction&, const RenderRequest&)>;

// Mapper name -> renderer: "hwrc", "softrc", "reference", "exact", "vtk-gpu", "vtk-cpu", "3dtm".
const std::map<std::string, MapperFunction>& mapperTable();
std::vector<std::string> mapperNames();

// Throws std::invalid_argument for an unknown mapper or bad request values.
RenderResult renderTimed(const Volume& volume, const TransferFunction& tf,
                         const RenderRequest& request);
// Phase `phase` of the series, or request.cardiacTime when set (see there). Throws
// std::out_of_range for a phase past the last, std::invalid_argument as renderTimed.
RenderResult renderSeries(const PhaseSeries& series, std::size_t phase, const TransferFunction& tf,
                          const RenderRequest& request);
// The phase nearest to R-R fraction `fraction` (wrapping), what non-hwrc mappers draw for it.
std::size_t nearerPhase(const PhaseSeries& series, double fraction);
RgbaImage renderImage(const Volume& volume, const TransferFunction& tf,
                      const RenderRequest& request);

// Any VTK volume mapper the caller has set up (its input is set here), drawn like vtk-gpu and
// vtk-cpu and read back from the 8-bit window; the mapper stays the caller's to inspect.
RenderResult renderVtkMapper(const Volume& volume, const TransferFunction& tf,
                             const RenderRequest& request, vtkVolumeMapper* mapper);

}  // namespace cardio
