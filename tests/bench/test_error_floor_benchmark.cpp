// The error-floor suite's measuring tools against known answers: image moments of a
// hand-made image, the projection against VTK's own composite matrix and a closed form, and
// the bright-voxel probe, which our CPU raycaster and the reference must put within 0.1 px
// of the projected voxel centre (and so does vtk-cpu's own ray image, before it is displayed).
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include <vtkCamera.h>
#include <vtkMatrix4x4.h>

#include "bench/ErrorFloorBenchmark.h"

namespace cardio {
namespace {

const RegistrationProbe& probeNamed(const std::vector<RegistrationProbe>& probes,
                                    const std::string& name) {
  for (const auto& p : probes)
    if (p.name == name) return p;
  throw std::invalid_argument("no probe " + name);
}

TEST(ErrorFloorBenchmark, MomentsOfAHandMadeImage) {
  RgbaImage image(16, 8);
  image.fill(0, 0, 0, 0);
  // Weights 1 at (10, 2) and 3 at (11, 2): centroid x = (10 + 33) / 4, y = 2.
  float* a = image.pixel(10, 2);
  a[0] = a[1] = a[2] = 0.25f;
  float* b = image.pixel(11, 2);
  b[0] = b[1] = b[2] = 0.75f;
  const ImageMoments m = intensityMoments(image);
  EXPECT_NEAR(m.total, 1.0, 1e-6);
  EXPECT_NEAR(m.centroid.x, 10.75, 1e-6);
  EXPECT_NEAR(m.centroid.y, 2.0, 1e-6);
  EXPECT_NEAR(m.sigmaX, std::sqrt(0.25 * 0.75), 1e-6);  // two points one pixel apart
  EXPECT_NEAR(m.sigmaY, 0.0, 1e-6);
  RgbaImage black(4, 4);
  black.fill(0, 0, 0, 1);
  EXPECT_THROW(intensityMoments(black), std::invalid_argument);
}

// Pixel coordinates of `p` through VTK's composite projection: NDC = M p / w, then
// RENDERING.md's pixel centres, NDC x = 2(px + 0.5)/W - 1.
PixelPoint throughVtkMatrix(const VolumeGeometry& g, const ViewSpec& view, const Vec3& p, int w,
                            int h) {
  const auto camera = makeCamera(g, view);
  vtkMatrix4x4* m = camera->GetCompositeProjectionTransformMatrix(double(w) / h, -1, 1);
  const double in[4] = {p[0], p[1], p[2], 1.0};
  double out[4];
  m->MultiplyPoint(in, out);
  return {0.5 * (out[0] / out[3] + 1) * w - 0.5, 0.5 * (out[1] / out[3] + 1) * h - 0.5};
}

TEST(ErrorFloorBenchmark, ProjectionAgreesWithVtksMatrixAndTheClosedForm) {
  const auto probes = registrationProbes();
  const VolumeGeometry& g = probeNamed(probes, "voxel-anterior").volume.geometry();
  const Vec3 p = g.voxelToWorld({13, 9, 11});
  for (const ViewSpec& view : {ViewSpec{0, 0, 1, true}, ViewSpec{90, 0, 1, true},
                               ViewSpec{30, -20, 1.3, true}, ViewSpec{30, -20, 1, false}}) {
    const PixelPoint ours = projectToPixel(g, view, p, 160, 120);
    const PixelPoint vtk = throughVtkMatrix(g, view, p, 160, 120);
    EXPECT_NEAR(ours.x, vtk.x, 1e-6) << view.azimuth << " " << view.parallel;
    EXPECT_NEAR(ours.y, vtk.y, 1e-6) << view.azimuth << " " << view.parallel;
  }
  // Anterior, parallel: image x is world x, image y is world z, the volume centre lands on
  // the image centre and the image height spans twice the half diagonal of the box.
  const Vec3 e = g.extent();
  const double halfDiagonal = 0.5 * std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
  const double ppm = 128 / (2 * halfDiagonal);
  EXPECT_NEAR(pixelsPerMm(g, {0, 0, 1, true}, 128), ppm, 1e-9);
  const Vec3 centre = g.voxelToWorld({15.5, 11.5, 9.5});
  const PixelPoint at = projectToPixel(g, {0, 0, 1, true}, p, 128, 128);
  EXPECT_NEAR(at.x, 63.5 + (p[0] - centre[0]) * ppm, 1e-9);
  EXPECT_NEAR(at.y, 63.5 + (p[2] - centre[2]) * ppm, 1e-9);
}

TEST(ErrorFloorBenchmark, SoftrcReferenceAndVtkCpuRaysPutTheBrightVoxelWhereItProjects) {
  const auto probes = registrationProbes();
  for (const char* name : {"voxel-anterior", "voxel-lateral"})
    for (const char* mapper : {"softrc", "reference", kVtkCpuRays}) {
      const ProbeRecord r = measureProbe(probeNamed(probes, name), mapper, 128, 0.125);
      EXPECT_LT(std::abs(r.dx()), 0.1) << name << " " << mapper;
      EXPECT_LT(std::abs(r.dy()), 0.1) << name << " " << mapper;
      // A trilinear voxel reaches one voxel either side: its light is about a voxel wide.
      EXPECT_GT(r.sigmaX, 0.3) << name;
      EXPECT_LT(r.sigmaX, 3.0) << name;
    }
}

TEST(ErrorFloorBenchmark, TheBoxSpansVoxelCentres) {
  const auto probes = registrationProbes();
  const RegistrationProbe& box = probeNamed(probes, "box");
  const auto& n = box.volume.dimensions();
  for (const char* mapper : {"softrc", "vtk-gpu"}) {
    const ProbeRecord r = measureProbe(box, mapper, 128, 0.25);
    // (n - 1) voxels wide; a box reaching half a voxel past the centres would be n.
    EXPECT_NEAR(r.boxWidthXVoxels, n[0] - 1, 0.3) << mapper;
    EXPECT_NEAR(r.boxWidthYVoxels, n[2] - 1, 0.3) << mapper;
    EXPECT_NEAR(r.dx(), 0.0, 0.05) << mapper;
    EXPECT_NEAR(r.dy(), 0.0, 0.05) << mapper;
  }
}

TEST(ErrorFloorBenchmark, VtkCpusFixedPointCompositingBiasesAUniformSlabUpwards) {
  for (double opacity : {0.03, 0.003}) {
    const SlabRecord r = measureSlab(opacity, 0.0625);
    const double exact = 1 - std::pow(1 - opacity, r.lengthMm);  // unit distance 1 mm
    EXPECT_NEAR(r.exact, exact, 1e-12);
    EXPECT_NEAR(255 * r.hwrc, 255 * exact, 0.05) << opacity;
    // About a grey level brighter than the closed form, as the 15-bit replay predicts.
    EXPECT_GT(255 * (r.vtkCpuRays - exact), 0.5) << opacity;
    EXPECT_NEAR(255 * r.vtkCpuRays, 255 * r.fixedPointModel, 0.5) << opacity;
  }
  // With exact arithmetic the replay would give the closed form: one sample of a slab is
  // the per-sample opacity itself, to 15 bits.
  EXPECT_NEAR(fixedPointSlab(0.5, 1.0, 1.0, 1.0), 0.5, 1.0 / 32767);
}

TEST(ErrorFloorBenchmark, SuiteMeasuresEveryVariantAndRefusesUnknownMappers) {
  FloorSuiteConfig c;
  c.probeSizes = {64};
  c.mappers = {"softrc"};
  c.datasets = {{"tiny", "phantom:size=32,phases=1,noise=0"}, {"gone", "/no/such/head.mhd"}};
  c.steps = {0.5};
  c.slabOpacities = {0.03};
  c.width = c.height = 48;
  int probes = 0, floors = 0;
  std::string said;
  const FloorSuiteResult r = runFloorSuite(
      c, [&](const ProbeRecord&) { ++probes; }, [](const SlabRecord&) {},
      [&](const FloorRecord&) { ++floors; }, [&](const std::string& line) { said += line + "\n"; });
  // The missing data set is named, not silently dropped, and nothing is measured on it.
  EXPECT_NE(said.find("gone: /no/such/head.mhd not found"), std::string::npos) << said;
  EXPECT_EQ(probes, 5);  // five probes, one mapper, one size
  EXPECT_EQ(r.probes.size(), 5u);
  // Per step: hwrc at three early terminations, vtk-gpu, and five measures of one vtk-cpu run.
  ASSERT_EQ(floors, 9);
  for (const auto& f : r.floors) {
    EXPECT_TRUE(std::isfinite(f.rmse)) << f.mapper << " " << f.variant;
    EXPECT_GE(f.maxErr, f.rmse) << f.mapper << " " << f.variant;
    EXPECT_GT(f.pixels, 0u) << f.mapper << " " << f.variant;
    // vtk-cpu's window image is its ray image drawn as the display model says, to 8 bits.
    if (f.variant == "displayed vs display model") {
      EXPECT_LT(f.rmse, 0.5);
      EXPECT_LE(f.maxErr, 1.01);
    }
  }
  c.mappers = {"no-such-mapper"};
  EXPECT_THROW(runFloorSuite(
                   c, [](const ProbeRecord&) {}, [](const SlabRecord&) {},
                   [](const FloorRecord&) {}, [](const std::string&) {}),
               std::invalid_argument);
}

}  // namespace
}  // namespace cardio
