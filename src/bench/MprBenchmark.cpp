#include "bench/MprBenchmark.h"

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkImageReslice.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkPointData.h>
#include <vtkTextureObject.h>

#include <algorithm>
#include <chrono>
#include <memory>
#include <stdexcept>

#include "bench/InterleavedTiming.h"
#include "bench/MprExtremeBenchmark.h"
#include "core/mpr/ResliceLattice.h"
#include "core/mpr/Reslicer.h"
#include "io/volume/SeriesLoader.h"
#include "io/volume/VtkImageConversion.h"
#include "render/GpuReslicer.h"
#include "render/OffscreenContext.h"
#include "render/PhaseTextureSet.h"

namespace cardio {

namespace {

using Clock = std::chrono::steady_clock;

// vtkImageReslice set up as an expert would for the same lattice: the image without its
// direction matrix (vtkImageReslice 9.1 ignores it), so the plane goes into the image's own frame
// (world' = origin + D^T (world - origin)); reslice axes = the columns right, up, normal through
// pixel (0, 0); output spacing = pixel spacing and the slab sample spacing; the slab centred on
// the plane with SlabNumberOfSlices samples; float output, -1024 HU background, two threads.
class VtkReslice {
 public:
  VtkReslice(const Volume& volume, int threads, bool optimised) : geometry_(volume.geometry()) {
    image_ = toVtkImage(volume);
    const double identity[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    image_->SetDirectionMatrix(identity);
    reslice_->SetInputData(image_);
    reslice_->SetInterpolationModeToLinear();
    reslice_->SetOutputScalarType(VTK_FLOAT);
    reslice_->SetBackgroundLevel(-1024.0);
    reslice_->SetNumberOfThreads(threads);
    reslice_->SetOutputOrigin(0, 0, 0);
    reslice_->SetOptimization(optimised);
  }

  void setup(const ReslicePlane& plane, SlabMode mode, const ResliceLattice& lattice) {
    vtkNew<vtkMatrix4x4> axes;
    const Vec3 right = inImageFrame(plane.right(), false), up = inImageFrame(plane.up(), false),
               normal = inImageFrame(plane.normal(), false);
    // The optimised path for axis-aligned axes (vtkReslicePermuteExecute) starts a slab N/2
    // sample spacings below the plane, its general path (N - 1)/2 below: half a sample apart.
    // Moving the plane half a sample up puts both on the same samples.
    const bool permuted =
        reslice_->GetOptimization() && axisAligned(right) && axisAligned(up) && axisAligned(normal);
    const double shift = permuted && lattice.samples > 1 ? 0.5 * lattice.sampleSpacingMm : 0.0;
    const Vec3 columns[4] = {right, up, normal, inImageFrame(plane.pixelCentre(0, 0, shift), true)};
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 3; ++r) axes->SetElement(r, c, columns[c][r]);
    reslice_->SetResliceAxes(axes);
    reslice_->SetOutputSpacing(plane.spacingX(), plane.spacingY(),
                               lattice.samples > 1 ? lattice.sampleSpacingMm : 1.0);
    reslice_->SetOutputExtent(0, plane.width() - 1, 0, plane.height() - 1, 0, 0);
    reslice_->SetSlabNumberOfSlices(lattice.samples);
    if (mode == SlabMode::Mean)
      reslice_->SetSlabModeToMean();
    else if (mode == SlabMode::MinIp)
      reslice_->SetSlabModeToMin();
    else
      reslice_->SetSlabModeToMax();
  }
  void run() {
    reslice_->Modified();
    reslice_->Update();
  }
  SliceImage image(int width, int height) const {
    SliceImage s(width, height, -1024.0f);
    const auto* v = static_cast<const float*>(
        reslice_->GetOutput()->GetPointData()->GetScalars()->GetVoidPointer(0));
    std::copy(v, v + s.pixelCount(), s.data());
    return s;
  }

 private:
  static bool axisAligned(const Vec3& v) { return std::count(v.begin(), v.end(), 0.0) == 2; }
  Vec3 inImageFrame(const Vec3& v, bool point) const {
    const Vec3& o = geometry_.origin;
    Vec3 d = point ? Vec3{v[0] - o[0], v[1] - o[1], v[2] - o[2]} : v;
    Vec3 out;
    for (int c = 0; c < 3; ++c) {
      out[c] = point ? o[c] : 0.0;
      for (int r = 0; r < 3; ++r) out[c] += geometry_.direction[r][c] * d[r];
    }
    return out;
  }
  VolumeGeometry geometry_;
  vtkSmartPointer<vtkImageData> image_;
  vtkNew<vtkImageReslice> reslice_;
};

struct Case {
  std::string view, slab;
  SlabMode mode;
};

ReslicePlane benchPlane(const std::string& view, const VolumeGeometry& g, const MprSuiteConfig& c) {
  const Vec3 centre = g.voxelToWorld(
      {0.5 * (g.dimensions[0] - 1), 0.5 * (g.dimensions[1] - 1), 0.5 * (g.dimensions[2] - 1)});
  if (view == "axial") return ReslicePlane::axial(centre, c.spacingMm, c.size, c.size);
  return ReslicePlane::oblique(centre, {0.3, 0.2, 1.0}, c.spacingMm, c.size, c.size);
}

void runStatic(const MprSuiteConfig& config, const Volume& volume, std::vector<MprRecord>& rows,
               const std::function<void(const MprRecord&)>& onRow) {
  // vtkImageReslice as configured by default (optimised for axis-aligned axes) and its general
  // path, whose image is the reference.
  VtkReslice vtk(volume, config.threads, true), general(volume, config.threads, false);
  std::unique_ptr<OffscreenContext> context;
  std::unique_ptr<PhaseTextureSet> textures;
  std::unique_ptr<GpuReslicer> gpu;
  if (config.gpu) {
    auto one = std::make_shared<PhaseSeries>();
    one->add(volume, 0.0, config.input);
    context = std::make_unique<OffscreenContext>();
    textures = std::make_unique<PhaseTextureSet>(one);
    gpu = std::make_unique<GpuReslicer>();
  }
  const Case cases[] = {{"axial", "thin", SlabMode::Thin}, {"axial", "mip", SlabMode::Mip},
                        {"axial", "mean", SlabMode::Mean}, {"oblique", "thin", SlabMode::Thin},
                        {"oblique", "mip", SlabMode::Mip}, {"oblique", "mean", SlabMode::Mean}};
  for (const Case& c : cases) {
    const ReslicePlane plane = benchPlane(c.view, volume.geometry(), config);
    Reslicer::Options o;
    o.mode = c.mode;
    o.slabMm = c.mode == SlabMode::Thin ? 0.0 : config.slabMm;
    o.threads = config.threads;
    const ResliceLattice lattice =
        ResliceLattice::build(volume.geometry(), plane, o.slabMm, o.mode);
    vtk.setup(plane, c.mode, lattice);
    general.setup(plane, c.mode, lattice);
    Reslicer::Options sampled = o;
    sampled.sampledExtremes = true;
    // A MIP also by the sampled fold it replaced, timed beside it (docs/MPR.md).
    const bool mip = c.mode == SlabMode::Mip;
    std::vector<std::string> paths = {"vtk", "vtk-general", "cpu"};
    std::vector<SliceImage> images(6);
    std::vector<std::function<void()>> runs = {
        [&] { vtk.run(); }, [&] { general.run(); },
        [&] { images[2] = Reslicer(o).reslice(volume, plane); }};
    if (gpu) {
      paths.push_back("gpu");
      runs.push_back([&] {
        gpu->setOptions(o);
        images[3] = gpu->reslicePhase(context->window(), *textures, 0, plane);
      });
    }
    if (mip) {
      paths.push_back("cpu-sampled");
      runs.push_back([&] { images[4] = Reslicer(sampled).reslice(volume, plane); });
    }
    if (mip && gpu) {
      paths.push_back("gpu-sampled");
      runs.push_back([&] {
        gpu->setOptions(sampled);
        images[5] = gpu->reslicePhase(context->window(), *textures, 0, plane);
      });
    }
    const std::vector<double> ms = interleavedMedians(config.repeats, runs);
    images[0] = vtk.image(plane.width(), plane.height());
    images[1] = general.image(plane.width(), plane.height());
    auto imageOf = [&](const std::string& path) -> const SliceImage& {
      const char* order[6] = {"vtk", "vtk-general", "cpu", "gpu", "cpu-sampled", "gpu-sampled"};
      return images[std::find(order, order + 6, path) - order];
    };
    for (std::size_t k = 0; k < ms.size(); ++k) {
      const SliceImage& image = imageOf(paths[k]);
      MprRecord r{
          c.view,          c.slab, paths[k], ms[k], SliceImage::maxAbsDifference(image, images[1]),
          lattice.samples, {}};
      if (mip) r.error = extremeError(volume, plane, o.slabMm, true, image, config.errorStride);
      rows.push_back(r);
      onRow(r);
    }
  }
  if (gpu) {
    gpu->release(context->window());
    textures->release(context->window());
  }
}

// The cine's three views through the series' centre (axial, coronal, sagittal, the whole field
// of view), resliced at a cardiac time by either path.
class CineViews {
 public:
  CineViews(const MprSuiteConfig& config, const std::shared_ptr<const PhaseSeries>& series)
      : series_(series), cpu_(options(config)), gpu_(options(config)) {
    const VolumeGeometry& g = series->geometry();
    const Vec3 centre = g.voxelToWorld(
        {0.5 * (g.dimensions[0] - 1), 0.5 * (g.dimensions[1] - 1), 0.5 * (g.dimensions[2] - 1)});
    const double spacing =
        std::max({g.extent()[0], g.extent()[1], g.extent()[2]}) / (config.size - 1);
    const int n = config.size;
    planes_ = {ReslicePlane::axial(centre, spacing, n, n),
               ReslicePlane::coronal(centre, spacing, n, n),
               ReslicePlane::sagittal(centre, spacing, n, n)};
    if (config.gpu) {
      context_ = std::make_unique<OffscreenContext>();
      textures_ = std::make_unique<PhaseTextureSet>(series);
    }
  }
  ~CineViews() {
    if (!context_) return;
    gpu_.release(context_->window());
    textures_->release(context_->window());
  }
  CineViews(const CineViews&) = delete;
  CineViews& operator=(const CineViews&) = delete;

  // The three views at cardiac time `fraction` of R-R by `path` ("cpu" or "gpu").
  std::vector<SliceImage> frame(const std::string& path, double fraction) {
    std::vector<SliceImage> images;
    for (const ReslicePlane& plane : planes_)
      images.push_back(path == "gpu"
                           ? gpu_.resliceTime(context_->window(), *textures_, fraction, plane)
                           : cpu_.reslice(*series_, fraction, plane));
    return images;
  }

 private:
  static Reslicer::Options options(const MprSuiteConfig& config) {
    Reslicer::Options o;  // thin, trilinear
    o.threads = config.threads;
    return o;
  }
  std::shared_ptr<const PhaseSeries> series_;
  std::vector<ReslicePlane> planes_;
  const Reslicer cpu_;
  GpuReslicer gpu_;
  std::unique_ptr<OffscreenContext> context_;
  std::unique_ptr<PhaseTextureSet> textures_;
};

// Frame f's cardiac time: 1 / frames of R-R a frame, at the middle of its slot.
double cineFraction(int f, int frames) { return std::fmod((f + 0.5) / frames, 1.0); }

// Frames per second of `path` (frames of three views), after a warm-up pass over the same times.
MprCineRecord runCine(const MprSuiteConfig& config, const std::string& path, CineViews& views,
                      std::size_t phases) {
  for (int f = 0; f < config.cineFrames; ++f) views.frame(path, cineFraction(f, config.cineFrames));
  const auto t0 = Clock::now();
  for (int f = 0; f < config.cineFrames; ++f) views.frame(path, cineFraction(f, config.cineFrames));
  const double s = std::chrono::duration<double>(Clock::now() - t0).count();
  MprCineRecord r;
  r.path = path;
  r.phases = int(phases);
  r.size = config.size;
  r.frames = config.cineFrames;
  r.fps = config.cineFrames / s;
  r.targetFps = phases * config.heartRateBpm / 60.0;
  return r;
}

// Max |HU| between the two paths' views over every frame of the cine (untimed).
double cineDifference(const MprSuiteConfig& config, CineViews& views) {
  double diff = 0;
  for (int f = 0; f < config.cineFrames; ++f) {
    const double t = cineFraction(f, config.cineFrames);
    const std::vector<SliceImage> cpu = views.frame("cpu", t), gpu = views.frame("gpu", t);
    for (std::size_t v = 0; v < cpu.size(); ++v)
      diff = std::max(diff, SliceImage::maxAbsDifference(cpu[v], gpu[v]));
  }
  return diff;
}

}  // namespace

MprSuiteResult runMprSuite(const MprSuiteConfig& config,
                           const std::function<void(const MprRecord&)>& onRow,
                           const std::function<void(const MprExtremeRecord&)>& onExtreme,
                           const std::function<void(const MprCineRecord&)>& onCine,
                           const std::function<void(const std::string&)>& progress) {
  if (config.size < 8 || config.repeats < 1 || config.cineFrames < 1 || config.threads < 1 ||
      !(config.spacingMm > 0) || !(config.slabMm > 0))
    throw std::invalid_argument(
        "mpr suite: size >= 8, repeats, frames and threads >= 1, "
        "spacing and slab > 0");
  MprSuiteResult result;
  if (!config.input.empty()) {
    progress("loading " + config.input);
    const PhaseSeries head = loadSeries(config.input);
    runStatic(config, head.phase(0).volume, result.rows, onRow);
  }
  if (!config.extremes.input.empty()) {
    progress("MIP and MinIP: exact against sampled on " + config.extremes.input);
    MprExtremeConfig extremes = config.extremes;
    extremes.repeats = config.repeats;
    extremes.threads = config.threads;
    extremes.gpu = config.gpu;
    result.extremes = runMprExtremes(extremes, onExtreme);
  }
  if (!config.cineInput.empty()) {
    progress("loading " + config.cineInput);
    auto series = std::make_shared<const PhaseSeries>(loadSeries(config.cineInput));
    CineViews views(config, series);
    std::vector<MprCineRecord> cine = {runCine(config, "cpu", views, series->size())};
    if (config.gpu) {
      cine.push_back(runCine(config, "gpu", views, series->size()));
      cine[0].maxDiffVsOther = cine[1].maxDiffVsOther = cineDifference(config, views);
    }
    for (const MprCineRecord& r : cine) {
      result.cine.push_back(r);
      onCine(r);
    }
  }
  return result;
}

double speedupOverVtk(const std::vector<MprRecord>& rows, const std::string& view,
                      const std::string& slab, const std::string& path) {
  double vtk = 0, ours = 0;
  for (const auto& r : rows)
    if (r.view == view && r.slab == slab) {
      if (r.path == "vtk") vtk = r.ms;
      if (r.path == path) ours = r.ms;
    }
  return vtk > 0 && ours > 0 ? vtk / ours : 0.0;
}

}  // namespace cardio
