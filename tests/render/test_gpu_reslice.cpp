// The GLSL reslice through the resident phase textures against the CPU Reslicer.
//
// Tolerance (docs/MPR.md): the voxels decode exactly (round(texel * 32767)), so the two differ
// only by float (2^-24) rounding: of the sample position (a few operations on coordinates up to
// N voxels, each moving the value by at most the largest HU step G between neighbours), of the
// seven trilinear lerps and the time blend (values up to H = max |HU|), and of a mean slab's sum
// over M samples:
//     |GPU - CPU| <= 2^-24 (8 N G + 32 H + M H).
// Axis-aligned planes through voxel centres have integer positions and agree exactly.
#include <gtest/gtest.h>

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkRenderWindow.h>
#include <vtkTextureObject.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <random>

#include "core/PhaseSeries.h"
#include "core/mpr/ResliceLattice.h"
#include "core/mpr/Reslicer.h"
#include "render/GpuReslicer.h"
#include "render/PhaseTextureSet.h"
#include "render/SharedXDisplay.h"

namespace cardio {
namespace {

Volume randomPhase(int seed) {
  VolumeGeometry g;
  g.dimensions = {29, 23, 17};
  g.spacing = {0.7, 0.9, 1.3};
  g.origin = {-12.5, 30.25, 101.0};
  const double c = std::cos(0.4), s = std::sin(0.4);
  g.direction = Mat3{{{c, -s, 0}, {s, c, 0}, {0, 0, 1}}};
  Volume v(g);
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> hu(-1024, 3071);
  for (std::size_t i = 0; i < v.voxelCount(); ++i) v.data()[i] = static_cast<int16_t>(hu(rng));
  return v;
}

double tolerance(const Volume& v, int samples) {
  const auto& n = v.dimensions();
  double h = 0, g = 0;
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        const double x = v.at(i, j, k);
        h = std::max(h, std::abs(x));
        if (i + 1 < n[0]) g = std::max(g, std::abs(x - v.at(i + 1, j, k)));
        if (j + 1 < n[1]) g = std::max(g, std::abs(x - v.at(i, j + 1, k)));
        if (k + 1 < n[2]) g = std::max(g, std::abs(x - v.at(i, j, k + 1)));
      }
  const double coordinates = 2.0 * *std::max_element(n.begin(), n.end());
  return std::ldexp(8 * coordinates * g + 32 * h + samples * h, -24);
}

class GpuReslice : public ::testing::Test {
 protected:
  void SetUp() override {
    auto series = std::make_shared<PhaseSeries>();
    series->add(randomPhase(1), 0);
    series->add(randomPhase(2), 50);
    series_ = series;
    textures_ = std::make_unique<PhaseTextureSet>(series);
    attachSharedXDisplay(window_);
    window_->SetOffScreenRendering(1);
    window_->SetSize(64, 64);
    gl_ = vtkOpenGLRenderWindow::SafeDownCast(window_);
    ASSERT_NE(gl_, nullptr);
    gl_->Initialize();
  }
  void TearDown() override {
    gpu_.release(window_);
    textures_->release(window_);
  }
  const Volume& phase(int k) const { return series_->phase(k).volume; }

  // CPU and GPU images of phase 0 (or the cardiac time) with `o`: same inside mask, HU within
  // the stated tolerance; returns the largest difference.
  double compare(const ReslicePlane& plane, const Reslicer::Options& o, double time = -1) {
    gpu_.setOptions(o);
    const SliceImage gpu = time < 0 ? gpu_.reslicePhase(gl_, *textures_, 0, plane)
                                    : gpu_.resliceTime(gl_, *textures_, time, plane);
    const SliceImage cpu = time < 0 ? Reslicer(o).reslice(phase(0), plane)
                                    : Reslicer(o).reslice(*series_, time, plane);
    const int samples = ResliceLattice::build(phase(0).geometry(), plane, o.slabMm, o.mode).samples;
    for (int y = 0; y < plane.height(); ++y)
      for (int x = 0; x < plane.width(); ++x) EXPECT_EQ(gpu.inside(x, y), cpu.inside(x, y));
    const double worst = SliceImage::maxAbsDifference(gpu, cpu);
    EXPECT_LE(worst, tolerance(phase(0), samples)) << plane.describe();
    std::cerr << "max |GPU - CPU| " << worst << " HU (bound " << tolerance(phase(0), samples)
              << ")\n";
    return worst;
  }

  std::shared_ptr<const PhaseSeries> series_;
  std::unique_ptr<PhaseTextureSet> textures_;
  vtkNew<vtkRenderWindow> window_;
  vtkOpenGLRenderWindow* gl_ = nullptr;
  GpuReslicer gpu_;
};

TEST_F(GpuReslice, AxisAlignedThroughVoxelCentresIsExact) {
  const auto& g = phase(0).geometry();
  const Vec3 right{g.direction[0][0], g.direction[1][0], g.direction[2][0]};
  const Vec3 up{g.direction[0][1], g.direction[1][1], g.direction[2][1]};
  const ReslicePlane layer(g.voxelToWorld({14, 11, 6}), right, up, 0.7, 0.9, 29, 23);
  for (auto interpolation : {ResliceInterpolation::Linear, ResliceInterpolation::Nearest}) {
    Reslicer::Options o;
    o.interpolation = interpolation;
    EXPECT_EQ(compare(layer, o), 0.0);
    gpu_.setOptions(o);
    const SliceImage s = gpu_.reslicePhase(gl_, *textures_, 1, layer);
    for (int y = 0; y < 23; ++y)
      for (int x = 0; x < 29; ++x) ASSERT_EQ(s.at(x, y), float(phase(1).at(x, y, 6)));
  }
}

TEST_F(GpuReslice, ObliqueThinAndSlabsMatchTheCpu) {
  const auto& g = phase(0).geometry();
  const ReslicePlane plane =
      ReslicePlane::oblique(g.voxelToWorld({14.2, 10.7, 8.1}), {0.3, -0.4, 0.9}, 0.43, 37, 31);
  Reslicer::Options o;
  EXPECT_GT(compare(plane, o), 0.0);  // not trivially equal: rounding does show
  o.slabMm = 5.0;
  for (SlabMode mode : {SlabMode::Mip, SlabMode::MinIp, SlabMode::Mean}) {
    o.mode = mode;
    compare(plane, o);
  }
}

TEST_F(GpuReslice, PaddingAndTheCardiacTimeMatchTheCpu) {
  const auto& g = phase(0).geometry();
  Reslicer::Options o;
  o.padding = -2048;
  // Centred near a corner: most of the plane is padding.
  compare(ReslicePlane::oblique(g.voxelToWorld({1.3, 0.6, 8.2}), {0.2, 0.1, 1}, 0.6, 33, 33), o);
  const ReslicePlane plane =
      ReslicePlane::oblique(g.voxelToWorld({14.2, 10.7, 8.1}), {0.1, 0.5, 0.7}, 0.5, 21, 19);
  compare(plane, o, 0.15);  // 30 % between the two phases
  o.mode = SlabMode::Mean;
  o.slabMm = 3;
  compare(plane, o, 0.4);
}

// A 1.7 x 1.7 x 2.5 mm volume of random HU: an axial 7 mm slab centred on a voxel centre holds
// three voxel planes, and samples half a voxel apart miss where the field peaks between them.
Volume anisotropic() {
  VolumeGeometry g;
  g.dimensions = {24, 22, 14};
  g.spacing = {1.7, 1.7, 2.5};
  g.origin = {-20, -18, 30};
  Volume v(g);
  std::mt19937 rng(21);
  std::uniform_int_distribution<int> hu(-900, 1600);
  for (std::size_t i = 0; i < v.voxelCount(); ++i) v.data()[i] = static_cast<int16_t>(hu(rng));
  return v;
}

// The field along pixel (x, y)'s slab normal, from this test's own trilinear (axis-aligned grid,
// edges extended): its extreme over 1000 samples per voxel of the slab.
double bruteSlab(const Volume& v, const ReslicePlane& plane, double slabMm, int x, int y,
                 bool maximum, int& samples) {
  const VolumeGeometry& g = v.geometry();
  samples = static_cast<int>(std::ceil(slabMm / 1.7 * 1000));
  double best = maximum ? -1e300 : 1e300;
  for (int s = 0; s <= samples; ++s) {
    const Vec3 p = plane.pixelCentre(x, y, slabMm * (double(s) / samples - 0.5));
    double f[3];
    int lo[3], hi[3];
    for (int a = 0; a < 3; ++a) {
      const double c = std::clamp((p[a] - g.origin[a]) / g.spacing[a], 0.0, g.dimensions[a] - 1.0);
      lo[a] = std::min(static_cast<int>(c), g.dimensions[a] - 2);
      hi[a] = lo[a] + 1;
      f[a] = c - lo[a];
    }
    double value = 0;
    for (int corner = 0; corner < 8; ++corner) {
      const int i = corner & 1 ? hi[0] : lo[0], j = corner & 2 ? hi[1] : lo[1],
                k = corner & 4 ? hi[2] : lo[2];
      value += v.at(i, j, k) * (corner & 1 ? f[0] : 1 - f[0]) * (corner & 2 ? f[1] : 1 - f[1]) *
               (corner & 4 ? f[2] : 1 - f[2]);
    }
    best = maximum ? std::max(best, value) : std::min(best, value);
  }
  return best;
}

double largestStep(const Volume& v) {
  const auto& n = v.dimensions();
  double g = 0;
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        if (i + 1 < n[0]) g = std::max(g, std::abs(double(v.at(i, j, k)) - v.at(i + 1, j, k)));
        if (j + 1 < n[1]) g = std::max(g, std::abs(double(v.at(i, j, k)) - v.at(i, j + 1, k)));
        if (k + 1 < n[2]) g = std::max(g, std::abs(double(v.at(i, j, k)) - v.at(i, j, k + 1)));
      }
  return g;
}

// MIP and MinIP slabs, CPU and GLSL, axis-aligned (centred on a voxel centre) and oblique,
// against brute force: never below it, and above it by at most the brute force's own bound
// (sqrt(3) G h / 2, h its sample step in voxels) plus float rounding (0.05 HU). The lattice's
// samples alone (the sampled fold, sampledExtremes) read below at most pixels.
TEST_F(GpuReslice, MipAndMinIpSlabsAreTheFieldsExtremes) {
  auto series = std::make_shared<PhaseSeries>();
  series->add(anisotropic(), 0);
  PhaseTextureSet textures(series);
  const Volume& v = series->phase(0).volume;
  const VolumeGeometry& g = v.geometry();
  const double bound = std::sqrt(3.0) * largestStep(v);
  const ReslicePlane planes[] = {
      ReslicePlane::axial(g.voxelToWorld({11.5, 10.5, 7}), 0.85, 41, 37),
      ReslicePlane::oblique(g.voxelToWorld({11.5, 10.5, 7}), {0.3, 0.2, 1.0}, 0.85, 33, 31)};
  for (const ReslicePlane& plane : planes)
    for (SlabMode mode : {SlabMode::Mip, SlabMode::MinIp}) {
      Reslicer::Options o;
      o.mode = mode;
      o.slabMm = 7.0;
      gpu_.setOptions(o);
      const SliceImage onGpu = gpu_.reslicePhase(gl_, textures, 0, plane);
      const SliceImage onCpu = Reslicer(o).reslice(v, plane);
      o.sampledExtremes = true;
      const SliceImage sampled = Reslicer(o).reslice(v, plane);
      const bool maximum = mode == SlabMode::Mip;
      int below = 0, pixels = 0;
      for (int y = 0; y < plane.height(); ++y)
        for (int x = 0; x < plane.width(); ++x) {
          ASSERT_TRUE(onCpu.inside(x, y) && onGpu.inside(x, y));
          int samples;
          const double brute = bruteSlab(v, plane, 7.0, x, y, maximum, samples);
          const double slack = bound * (7.0 / 1.7) / samples / 2;
          for (const SliceImage* image : {&onCpu, &onGpu}) {
            const double over = maximum ? image->at(x, y) - brute : brute - image->at(x, y);
            ASSERT_GE(over, -0.05) << plane.describe() << " pixel " << x << "," << y;
            ASSERT_LE(over, slack + 0.05) << plane.describe() << " pixel " << x << "," << y;
          }
          below += (maximum ? brute - sampled.at(x, y) : sampled.at(x, y) - brute) > 0.01;
          ++pixels;
        }
      EXPECT_GT(below, pixels / 4) << plane.describe();
      std::cerr << slabModeName(mode) << " " << plane.describe() << ": the sampled fold below "
                << "the field at " << below << " of " << pixels << " pixels\n";
    }
  textures.release(window_);
}

}  // namespace
}  // namespace cardio
