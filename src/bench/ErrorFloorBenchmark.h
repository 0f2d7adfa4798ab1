#pragma once
// `bench --suite floors`: where VTK's error floors come from (issue 8, section 2). First the
// registration probes: a bright voxel, one-voxel-thick planes and a uniform box at known world
// positions in a volume with an off-centre origin and anisotropic spacing, drawn by every
// mapper in parallel projection; each image's intensity-weighted centroid and RMS width are
// set against the true position projected with the camera's own vectors. Then a uniform slab
// against its closed form (vtk-cpu's 15-bit compositing), and on real data against the
// reference: hwrc at its default early termination and at each VTK mapper's fixed one, vtk-gpu,
// and vtk-cpu both as displayed and as its own ray image before its display stage.
#include <functional>
#include <string>
#include <vector>

#include "bench/RaycastBenchmark.h"
#include "core/raycast/RgbaImage.h"
#include "core/raycast/TransferFunction.h"
#include "core/Volume.h"
#include "render/CameraSetup.h"

namespace cardio {

// A point on the image in pixel coordinates: pixel (px, py)'s centre is (px, py), py = 0 at the
// bottom row (RENDERING.md: NDC x = 2(px + 0.5)/W - 1).
struct PixelPoint {
  double x = 0, y = 0;
};

// Where the camera of `view` (CameraSetup, for a volume of `geometry`) puts world point `p`
// on a width x height image, from the camera's position, focal point, view-up and view angle
// or parallel scale (not from its projection matrix).
PixelPoint projectToPixel(const VolumeGeometry& geometry, const ViewSpec& view, const Vec3& p,
                          int width, int height);
// Image pixels per world mm at the focal plane for that camera.
double pixelsPerMm(const VolumeGeometry& geometry, const ViewSpec& view, int height);

// Intensity-weighted moments of an image over a black background; the weight of a pixel is
// the mean of its r, g, b.
struct ImageMoments {
  double total = 0;  // sum of weights
  PixelPoint centroid;
  double sigmaX = 0;  // RMS width about the centroid, pixels
  double sigmaY = 0;
};
// Throws std::invalid_argument when the image has no light at all.
ImageMoments intensityMoments(const RgbaImage& image);

// One probe: a small volume, the transfer function it is drawn with, the view, and the world
// position of what should appear at the image centroid.
struct RegistrationProbe {
  std::string name;  // "voxel-anterior", "voxel-lateral", "plane-x", "plane-z", "box"
  Volume volume;
  TransferFunction tf;
  ViewSpec view;
  Vec3 truth{0, 0, 0};
  bool measuresX = true, measuresY = true;  // which image axes the probe pins down
};
// The five probes, in one 32x24x20 grid, spacing 0.8 x 1.1 x 1.7 mm, origin (-12.3, 5.7, 31.9).
std::vector<RegistrationProbe> registrationProbes();

struct ProbeRecord {
  std::string probe, mapper;
  int width = 0, height = 0;
  PixelPoint truth, centroid;
  double sigmaX = 0, sigmaY = 0;  // pixels
  double pixelsPerMm = 0;
  bool measuresX = true, measuresY = true;
  // For the box: its width on the image (from the RMS width of a flat rectangle, sqrt(12
  // sigma^2 + 1) pixels) in voxels, and the same for a box spanning voxel centres (n - 1) or
  // reaching half a voxel beyond them (n).
  double boxWidthXVoxels = 0, boxWidthYVoxels = 0;

  double dx() const { return centroid.x - truth.x; }  // pixels
  double dy() const { return centroid.y - truth.y; }
  std::string toJson() const;
  std::string toText() const;  // one line for the terminal
};

// Besides the mappers of mapperTable(): vtk-cpu's own ray image (15-bit, one ray per pixel
// centre), read from the mapper before vtkRayCastImageDisplayHelper draws it into the window.
inline const char* const kVtkCpuRays = "vtk-cpu-rays";

// One mapper (or kVtkCpuRays) drawing one probe, jitter and early termination off.
ProbeRecord measureProbe(const RegistrationProbe& probe, const std::string& mapper, int size,
                         double step);

// A uniform box seen straight through (the box probe's grid, a flat white transfer function):
// the centre pixel's light against the closed form 1 - exp(-tau L), for hwrc and for vtk-cpu's
// ray image, beside a replay of vtk-cpu's 15-bit compositing (fixedPointSlab).
struct SlabRecord {
  double opacityPerMm = 0, step = 0, lengthMm = 0;
  double exact = 0, hwrc = 0, vtkCpuRays = 0, fixedPointModel = 0;  // 0..1
  std::string toJson() const;
  std::string toText() const;
};
SlabRecord measureSlab(double opacityPerUnit, double step);

// VTK 9.1's fixed-point compositing of round(lengthMm / stepMm) equal samples of a white medium
// (vtkFixedPointVolumeRayCastHelper's macros): the per-sample opacity table rounded to 15
// bits, and every product rounded up by adding 0x7fff before the shift. Returns the light.
double fixedPointSlab(double opacityPerUnit, double unitMm, double stepMm, double lengthMm);

struct FloorRecord {
  std::string dataset, mapper, variant;  // variant: the early termination, "ray image", ...
  double step = 0;
  int width = 0, height = 0;
  double rmse = 0, maxErr = 0;  // vs the reference, 0..255, as an 8-bit display shows it
  double ms = 0;
  std::size_t pixels = 0;  // pixels measured
  std::string toJson() const;
  std::string toText() const;
};

struct FloorSuiteConfig {
  std::vector<int> probeSizes{128, 256};  // two sizes: a shift in pixels or in voxels shows
  double probeStep = 0.125;
  std::vector<std::string> mappers;  // empty: every mapper (the reference included)
  std::vector<BenchmarkDataset> datasets;
  std::string preset = "cardiac";
  std::vector<double> steps{1, 0.5, 0.25, 0.125, 0.0625};
  std::vector<double> slabOpacities{0.03, 0.003};  // per mm
  int width = 256, height = 256;
  ViewSpec view;  // the raycast suite's first orbit view

  static FloorSuiteConfig standard(const std::string& headCtPath);
};

struct FloorSuiteResult {
  std::vector<ProbeRecord> probes;
  std::vector<SlabRecord> slabs;
  std::vector<FloorRecord> floors;
};

// `onProbe`, `onSlab` and `onFloor` see each record as it is measured, `progress` one line of
// what is being done (also naming a data set file that is missing, which is then not
// measured). Throws std::invalid_argument for an unknown mapper.
FloorSuiteResult runFloorSuite(const FloorSuiteConfig& config,
                               const std::function<void(const ProbeRecord&)>& onProbe,
                               const std::function<void(const SlabRecord&)>& onSlab,
                               const std::function<void(const FloorRecord&)>& onFloor,
                               const std::function<void(const std::string&)>& progress);

}  // namespace cardio
