#include "bench/MprExtremeBenchmark.h"

#include <vtkImageData.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkTextureObject.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "bench/InterleavedTiming.h"
#include "core/Median.h"
#include "core/mpr/Reslicer.h"
#include "io/volume/SeriesLoader.h"
#include "render/GpuReslicer.h"
#include "render/OffscreenContext.h"
#include "render/PhaseTextureSet.h"

namespace cardio {

namespace {

bool slabInside(const Volume& v, const ReslicePlane& plane, int x, int y, double slabMm) {
  for (double depth : {-0.5 * slabMm, 0.5 * slabMm}) {
    const Vec3 ijk = v.geometry().worldToVoxel(plane.pixelCentre(x, y, depth));
    for (int a = 0; a < 3; ++a)
      if (ijk[a] < -0.5 || ijk[a] > v.dimensions()[a] - 0.5) return false;
  }
  return true;
}

double largestStep(const Volume& v) {
  const auto& n = v.dimensions();
  double g = 0;
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        const double c = v.at(i, j, k);
        if (i + 1 < n[0]) g = std::max(g, std::abs(c - v.at(i + 1, j, k)));
        if (j + 1 < n[1]) g = std::max(g, std::abs(c - v.at(i, j + 1, k)));
        if (k + 1 < n[2]) g = std::max(g, std::abs(c - v.at(i, j, k + 1)));
      }
  return g;
}

ReslicePlane extremePlane(const std::string& view, const VolumeGeometry& g,
                          const MprExtremeConfig& c) {
  // The centre voxel's centre: an axial slab there holds the planes k - 1, k, k + 1.
  const Vec3 centre =
      g.voxelToWorld({std::floor(0.5 * g.dimensions[0]), std::floor(0.5 * g.dimensions[1]),
                      std::floor(0.5 * g.dimensions[2])});
  if (view == "axial") return ReslicePlane::axial(centre, c.spacingMm, c.size, c.size);
  return ReslicePlane::oblique(centre, {0.3, 0.2, 1.0}, c.spacingMm, c.size, c.size);
}

}  // namespace

ExtremeError extremeError(const Volume& volume, const ReslicePlane& plane, double slabMm,
                          bool maximum, const SliceImage& image, int stride) {
  const Vec3& s = volume.geometry().spacing;
  const int samples = static_cast<int>(std::ceil(slabMm / std::min({s[0], s[1], s[2]}) * 1000));
  // The brute force is short of the true extreme by at most sqrt(3) G h / 2.
  const double slack =
      std::sqrt(3.0) * largestStep(volume) * (slabMm / std::min({s[0], s[1], s[2]})) / samples / 2;
  ExtremeError e;
  std::vector<double> short_;
  for (int y = stride / 2; y < plane.height(); y += stride)
    for (int x = stride / 2; x < plane.width(); x += stride) {
      if (!image.inside(x, y) || !slabInside(volume, plane, x, y, slabMm)) continue;
      double brute = maximum ? -1e300 : 1e300;
      for (int k = 0; k <= samples; ++k) {
        const Vec3 ijk = volume.geometry().worldToVoxel(
            plane.pixelCentre(x, y, slabMm * (double(k) / samples - 0.5)));
        const double v = volume.sample(ijk[0], ijk[1], ijk[2]);
        brute = maximum ? std::max(brute, v) : std::min(brute, v);
      }
      const double deficit = maximum ? brute - image.at(x, y) : image.at(x, y) - brute;
      ++e.pixels;
      if (deficit > 0.01) short_.push_back(deficit);
      e.maxDeficit = std::max(e.maxDeficit, deficit);
      e.maxExcess = std::max(e.maxExcess, -deficit - slack);
    }
  if (e.pixels) e.belowFraction = double(short_.size()) / e.pixels;
  if (!short_.empty()) e.medianDeficit = median(short_);
  return e;
}

std::vector<MprExtremeRecord> runMprExtremes(
    const MprExtremeConfig& config, const std::function<void(const MprExtremeRecord&)>& onRow) {
  if (config.size < 8 || config.repeats < 1 || config.stride < 1 || !(config.slabMm > 0) ||
      !(config.spacingMm > 0))
    throw std::invalid_argument("mpr extremes: size >= 8, repeats and stride >= 1, slab > 0");
  auto series = std::make_shared<PhaseSeries>(loadSeries(config.input));
  const Volume& volume = series->phase(0).volume;
  std::unique_ptr<OffscreenContext> context;
  std::unique_ptr<PhaseTextureSet> textures;
  GpuReslicer gpu;
  if (config.gpu) {
    context = std::make_unique<OffscreenContext>();
    textures = std::make_unique<PhaseTextureSet>(series);
  }
  std::vector<MprExtremeRecord> rows;
  for (const char* view : {"axial", "oblique"})
    for (SlabMode mode : {SlabMode::Mip, SlabMode::MinIp}) {
      const ReslicePlane plane = extremePlane(view, volume.geometry(), config);
      Reslicer::Options exact;
      exact.mode = mode;
      exact.slabMm = config.slabMm;
      exact.threads = config.threads;
      Reslicer::Options sampled = exact;
      sampled.sampledExtremes = true;
      const char* paths[4] = {"cpu", "cpu-sampled", "gpu", "gpu-sampled"};
      SliceImage images[4];
      std::vector<std::function<void()>> runs = {
          [&] { images[0] = Reslicer(exact).reslice(volume, plane); },
          [&] { images[1] = Reslicer(sampled).reslice(volume, plane); }};
      for (int k = 0; k < 2 && config.gpu; ++k)
        runs.push_back([&, k] {
          gpu.setOptions(k == 0 ? exact : sampled);
          images[2 + k] = gpu.reslicePhase(context->window(), *textures, 0, plane);
        });
      const std::vector<double> ms = interleavedMedians(config.repeats, runs);
      for (std::size_t k = 0; k < ms.size(); ++k) {
        const MprExtremeRecord r{view, slabModeName(mode), paths[k], ms[k],
                                 extremeError(volume, plane, config.slabMm, mode == SlabMode::Mip,
                                              images[k], config.stride)};
        rows.push_back(r);
        onRow(r);
      }
    }
  if (config.gpu) {
    gpu.release(context->window());
    textures->release(context->window());
  }
  return rows;
}

double exactOverSampled(const std::vector<MprExtremeRecord>& rows, const std::string& view,
                        const std::string& mode, const std::string& path) {
  double exact = 0, sampled = 0;
  for (const MprExtremeRecord& r : rows)
    if (r.view == view && r.mode == mode) {
      if (r.path == path) exact = r.ms;
      if (r.path == path + "-sampled") sampled = r.ms;
    }
  return exact > 0 && sampled > 0 ? exact / sampled : 0.0;
}

}  // namespace cardio
