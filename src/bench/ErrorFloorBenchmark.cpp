#include "bench/ErrorFloorBenchmark.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include <nlohmann/json.hpp>
#include <vtkCamera.h>
#include <vtkFixedPointRayCastImage.h>
#include <vtkFixedPointVolumeRayCastMapper.h>
#include <vtkNew.h>

#include "core/ImageError.h"
#include "core/Vec3.h"
#include "io/PresetLibrary.h"
#include "io/volume/SeriesLoader.h"
#include "render/OffscreenRender.h"

namespace cardio {

namespace {

constexpr double kPi = 3.14159265358979323846;
// VTK 9.1's vtkGPUVolumeRayCastMapper stops a ray once its opacity passes 1 - 1/255;
// vtkFixedPointVolumeRayCastMapper once its 15-bit remaining opacity drops below 0xff.
constexpr double kVtkGpuEarlyTermination = 1.0 - 1.0 / 255.0;
constexpr double kVtkCpuEarlyTermination = 1.0 - 255.0 / 32767.0;

// The camera's own frame: eye, unit view direction, right and up (right = view x view-up).
struct CameraFrame {
  Vec3 eye, focal, view, right, up;
  bool parallel = false;
  double parallelScale = 1, viewAngleDeg = 30;
};

CameraFrame cameraFrame(const VolumeGeometry& geometry, const ViewSpec& spec) {
  const auto camera = makeCamera(geometry, spec);
  CameraFrame f;
  camera->GetPosition(f.eye.data());
  camera->GetFocalPoint(f.focal.data());
  Vec3 viewUp;
  camera->GetViewUp(viewUp.data());
  f.view = normalized(sub(f.focal, f.eye));
  f.right = normalized(cross(f.view, viewUp));
  f.up = cross(f.right, f.view);
  f.parallel = camera->GetParallelProjection() != 0;
  f.parallelScale = camera->GetParallelScale();
  f.viewAngleDeg = camera->GetViewAngle();
  return f;
}

// What vtkRayCastImageDisplayHelper (VTK 9.1) does with vtk-cpu's ray image: a quad over the
// pixels [origin, origin + inUse) textured from the first to the last texel centre, bilinear,
// so window pixel x samples the ray image at origin + (x - origin + 1/2)(n - 1)/n: half a pixel
// off at the quad's ends, exact only at its middle.
RgbaImage drawnLikeVtk(const RgbaImage& rays, const int origin[2], const int inUse[2]) {
  RgbaImage out(rays.width(), rays.height());
  out.fill(0, 0, 0, 0);
  const auto texel = [](int p, int o, int n, int& lo, double& f) {
    const double u = (p - o + 0.5) * (n - 1) / n;
    lo = std::min(int(u), n - 2);
    f = u - lo;
  };
  if (inUse[0] < 2 || inUse[1] < 2) return out;
  for (int y = origin[1]; y < std::min(origin[1] + inUse[1], rays.height()); ++y)
    for (int x = origin[0]; x < std::min(origin[0] + inUse[0], rays.width()); ++x) {
      int i, j;
      double fx, fy;
      texel(x, origin[0], inUse[0], i, fx);
      texel(y, origin[1], inUse[1], j, fy);
      const auto at = [&](int di, int dj, int c) {
        const int px = std::min(origin[0] + i + di, rays.width() - 1);
        const int py = std::min(origin[1] + j + dj, rays.height() - 1);
        return double(rays.pixel(px, py)[c]);
      };
      for (int c = 0; c < 4; ++c)
        out.pixel(x, y)[c] = float((1 - fy) * ((1 - fx) * at(0, 0, c) + fx * at(1, 0, c)) +
                                   fy * ((1 - fx) * at(0, 1, c) + fx * at(1, 1, c)));
    }
  return out;
}

// vtk-cpu as mapperTable() sets it up: the window image, and the image its ray caster
// computed (15-bit fixed point, premultiplied, one ray per pixel centre) before
// vtkRayCastImageDisplayHelper draws it, and that image drawn by drawnLikeVtk.
struct VtkCpuImages {
  RenderResult displayed;
  RgbaImage rays, modelled;
};

VtkCpuImages renderVtkCpuImages(const Volume& volume, const TransferFunction& tf,
                                const RenderRequest& request) {
  vtkNew<vtkFixedPointVolumeRayCastMapper> mapper;
  const double stepMm =
      request.step * std::min({volume.spacing()[0], volume.spacing()[1], volume.spacing()[2]});
  mapper->AutoAdjustSampleDistancesOff();
  mapper->LockSampleDistanceToInputSpacingOff();
  mapper->SetSampleDistance(stepMm);
  mapper->SetInteractiveSampleDistance(stepMm);
  mapper->SetImageSampleDistance(1.0);
  VtkCpuImages out{renderVtkMapper(volume, tf, request, mapper), {}, {}};
  vtkFixedPointRayCastImage* rays = mapper->GetRayCastImage();
  int origin[2], inUse[2], memory[2];
  rays->GetImageOrigin(origin);
  rays->GetImageInUseSize(inUse);
  rays->GetImageMemorySize(memory);
  out.rays = RgbaImage(request.width, request.height);
  out.rays.fill(0, 0, 0, 0);
  for (int j = 0; j < inUse[1]; ++j)
    for (int i = 0; i < inUse[0]; ++i) {
      const int x = origin[0] + i, y = origin[1] + j;
      if (x >= request.width || y >= request.height) continue;
      const unsigned short* v = rays->GetImage() + 4 * (std::size_t(j) * memory[0] + i);
      float* p = out.rays.pixel(x, y);
      for (int c = 0; c < 4; ++c) p[c] = float(v[c] / 32767.0);  // over a black background
    }
  out.modelled = drawnLikeVtk(out.rays, origin, inUse);
  return out;
}

RenderResult renderFloorMapper(const Volume& volume, const TransferFunction& tf,
                               const RenderRequest& request) {
  if (request.mapper != kVtkCpuRays) return renderTimed(volume, tf, request);
  VtkCpuImages images = renderVtkCpuImages(volume, tf, request);
  images.displayed.image = images.rays;
  return images.displayed;
}

}  // namespace

PixelPoint projectToPixel(const VolumeGeometry& geometry, const ViewSpec& view, const Vec3& p,
                          int width, int height) {
  const CameraFrame f = cameraFrame(geometry, view);
  const double aspect = double(width) / height;
  // Half the image height in world mm at the point's depth.
  const double halfHeight =
      f.parallel ? f.parallelScale
                 : dot(sub(p, f.eye), f.view) * std::tan(0.5 * f.viewAngleDeg * kPi / 180.0);
  const Vec3 d = f.parallel ? sub(p, f.focal) : sub(p, f.eye);
  const double ndcX = dot(d, f.right) / (halfHeight * aspect);
  const double ndcY = dot(d, f.up) / halfHeight;
  return {0.5 * (ndcX + 1.0) * width - 0.5, 0.5 * (ndcY + 1.0) * height - 0.5};
}

double pixelsPerMm(const VolumeGeometry& geometry, const ViewSpec& view, int height) {
  const CameraFrame f = cameraFrame(geometry, view);
  const double halfHeight =
      f.parallel ? f.parallelScale
                 : dot(sub(f.focal, f.eye), f.view) * std::tan(0.5 * f.viewAngleDeg * kPi / 180.0);
  return 0.5 * height / halfHeight;
}

ImageMoments intensityMoments(const RgbaImage& image) {
  ImageMoments m;
  double sx = 0, sy = 0, sxx = 0, syy = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const float* p = image.pixel(x, y);
      const double w = (double(p[0]) + p[1] + p[2]) / 3.0;
      m.total += w;
      sx += w * x;
      sy += w * y;
      sxx += w * x * x;
      syy += w * y * y;
    }
  if (!(m.total > 0)) throw std::invalid_argument("image moments: the image is black");
  m.centroid = {sx / m.total, sy / m.total};
  m.sigmaX = std::sqrt(std::max(0.0, sxx / m.total - m.centroid.x * m.centroid.x));
  m.sigmaY = std::sqrt(std::max(0.0, syy / m.total - m.centroid.y * m.centroid.y));
  return m;
}

std::vector<RegistrationProbe> registrationProbes() {
  VolumeGeometry g;
  g.dimensions = {32, 24, 20};
  g.spacing = {0.8, 1.1, 1.7};
  g.origin = {-12.3, 5.7, 31.9};
  const std::array<int, 3> at{13, 9, 11};  // off the grid centre on every axis
  // White light, opacity rising with HU: the pixel's light depends only on the optical depth
  // along its ray, so a point-symmetric feature projects symmetrically about its centre.
  const auto white = [](double opacityAt1000) {
    TransferFunction tf;
    tf.addColor(-1000, {1, 1, 1});
    tf.addColor(1000, {1, 1, 1});
    tf.addOpacity(-1000, 0.0);
    tf.addOpacity(1000, opacityAt1000);
    return tf;
  };
  // Seen edge-on, a plane is ~26 mm deep: fainter, so its profile is not clipped at full opacity.
  const TransferFunction voxelTf = white(0.6), planeTf = white(0.03);
  ViewSpec anterior{0, 0, 1, true}, lateral{90, 0, 1, true};
  const Vec3 voxelCentre = g.voxelToWorld({double(at[0]), double(at[1]), double(at[2])});

  std::vector<RegistrationProbe> probes;
  auto add = [&](const std::string& name, const TransferFunction& tf, const ViewSpec& view,
                 const Vec3& truth, bool mx, bool my,
                 const std::function<bool(int, int, int)>& bright, int16_t air) {
    RegistrationProbe p{name, Volume(g, air), tf, view, truth, mx, my};
    for (int k = 0; k < g.dimensions[2]; ++k)
      for (int j = 0; j < g.dimensions[1]; ++j)
        for (int i = 0; i < g.dimensions[0]; ++i)
          if (bright(i, j, k)) p.volume.at(i, j, k) = 1000;
    probes.push_back(std::move(p));
  };
  const auto voxel = [&](int i, int j, int k) { return i == at[0] && j == at[1] && k == at[2]; };
  add("voxel-anterior", voxelTf, anterior, voxelCentre, true, true, voxel, -1000);
  add("voxel-lateral", voxelTf, lateral, voxelCentre, true, true, voxel, -1000);
  add(
      "plane-x", planeTf, anterior, voxelCentre, true, false,
      [&](int i, int, int) { return i == at[0]; }, -1000);
  add(
      "plane-z", planeTf, anterior, voxelCentre, false, true,
      [&](int, int, int k) { return k == at[2]; }, -1000);
  // A faint uniform box (-900 HU: 0.03 per mm): its footprint's width tells where the mapper puts
  // the box faces.
  add(
      "box", voxelTf, anterior,
      g.voxelToWorld(
          {0.5 * (g.dimensions[0] - 1), 0.5 * (g.dimensions[1] - 1), 0.5 * (g.dimensions[2] - 1)}),
      true, true, [](int, int, int) { return false; }, -900);
  return probes;
}

ProbeRecord measureProbe(const RegistrationProbe& probe, const std::string& mapper, int size,
                         double step) {
  RenderRequest request;
  request.mapper = mapper;
  request.width = request.height = size;
  request.view = probe.view;
  request.step = step;
  request.jitter = false;
  request.earlyTermination = 1.0;
  // Measured as an 8-bit display shows it, like every mapper in the benchmark.
  const RgbaImage image = renderFloorMapper(probe.volume, probe.tf, request).image.quantized8();
  const ImageMoments m = intensityMoments(image);
  const VolumeGeometry& g = probe.volume.geometry();
  ProbeRecord r;
  r.probe = probe.name;
  r.mapper = mapper;
  r.width = r.height = size;
  r.truth = projectToPixel(g, probe.view, probe.truth, size, size);
  r.centroid = m.centroid;
  r.sigmaX = m.sigmaX;
  r.sigmaY = m.sigmaY;
  r.pixelsPerMm = pixelsPerMm(g, probe.view, size);
  r.measuresX = probe.measuresX;
  r.measuresY = probe.measuresY;
  if (probe.name == "box") {
    // Anterior view: image x is world x (axis i), image y is world z (axis k).
    r.boxWidthXVoxels = std::sqrt(12 * m.sigmaX * m.sigmaX + 1) / (r.pixelsPerMm * g.spacing[0]);
    r.boxWidthYVoxels = std::sqrt(12 * m.sigmaY * m.sigmaY + 1) / (r.pixelsPerMm * g.spacing[2]);
  }
  return r;
}

std::string ProbeRecord::toJson() const {
  return nlohmann::json{{"suite", "floors"},
                        {"kind", "probe"},
                        {"probe", probe},
                        {"mapper", mapper},
                        {"width", width},
                        {"height", height},
                        {"true_x", truth.x},
                        {"true_y", truth.y},
                        {"centroid_x", centroid.x},
                        {"centroid_y", centroid.y},
                        {"dx_px", measuresX ? nlohmann::json(dx()) : nlohmann::json(nullptr)},
                        {"dy_px", measuresY ? nlohmann::json(dy()) : nlohmann::json(nullptr)},
                        {"sigma_x_px", sigmaX},
                        {"sigma_y_px", sigmaY},
                        {"px_per_mm", pixelsPerMm},
                        {"box_width_x_voxels", boxWidthXVoxels},
                        {"box_width_y_voxels", boxWidthYVoxels}}
      .dump();
}

std::string ProbeRecord::toText() const {
  char line[256];
  const auto axis = [](bool measured, double d) {
    if (!measured) return std::string("      -");
    char t[32];
    std::snprintf(t, sizeof t, "%+7.3f", d);
    return std::string(t);
  };
  std::snprintf(line, sizeof line,
                "probe %-14s %-9s %4dpx  true (%7.2f, %7.2f)  d %s %s px  sigma %.2f %.2f px",
                probe.c_str(), mapper.c_str(), width, truth.x, truth.y,
                axis(measuresX, dx()).c_str(), axis(measuresY, dy()).c_str(), sigmaX, sigmaY);
  std::string out = line;
  if (probe == "box") {
    std::snprintf(line, sizeof line, "  box %.2f x %.2f voxels", boxWidthXVoxels, boxWidthYVoxels);
    out += line;
  }
  return out;
}

std::string FloorRecord::toText() const {
  char line[256];
  std::snprintf(line, sizeof line,
                "floor %-16s %-12s %-28s step %-6.3g rmse %7.3f  max %6.1f  %7zu px %8.1f ms",
                dataset.c_str(), mapper.c_str(), variant.c_str(), step, rmse, maxErr, pixels, ms);
  return line;
}

std::string FloorRecord::toJson() const {
  return nlohmann::json{{"suite", "floors"}, {"kind", "floor"},    {"dataset", dataset},
                        {"mapper", mapper},  {"variant", variant}, {"step", step},
                        {"width", width},    {"height", height},   {"rmse", rmse},
                        {"max_err", maxErr}, {"ms", ms},           {"pixels", pixels}}
      .dump();
}

FloorSuiteConfig FloorSuiteConfig::standard(const std::string& headCtPath) {
  FloorSuiteConfig c;
  c.datasets = {{"phantom", "phantom:phases=1"}, {"head", headCtPath}};
  return c;
}

namespace {

struct FloorVariant {
  std::string mapper, variant;
  double earlyTermination;
};

// The footprint less the pixels where `image` has nothing at all but the reference has more
// than 0.1 opacity: rays the mapper dropped, not ones it got slightly wrong.
std::vector<std::uint8_t> footprintWithoutDroppedRays(const RgbaImage& image,
                                                      const RgbaImage& reference) {
  std::vector<std::uint8_t> mask(image.pixelCount());
  for (std::size_t p = 0; p < mask.size(); ++p) {
    const float a = image.rgba()[4 * p + 3], r = reference.rgba()[4 * p + 3];
    mask[p] = (a > 1e-4f || r > 1e-4f) && !(a == 0.0f && r > 0.1f);
  }
  return mask;
}

}  // namespace

double fixedPointSlab(double opacityPerUnit, double unitMm, double stepMm, double lengthMm) {
  const unsigned scale = 32767, half = 0x7fff;  // VTKKW_FP_SCALE and the rounding term
  const double alphaStep = 1.0 - std::pow(1.0 - opacityPerUnit, stepMm / unitMm);
  const unsigned alpha = unsigned(alphaStep * scale + 0.5);  // the scalar opacity table
  const unsigned colour = (scale * alpha + half) >> 15;      // white times opacity
  unsigned accumulated = 0, remaining = scale;
  const int samples = int(std::lround(lengthMm / stepMm));
  for (int k = 0; k < samples && remaining >= 0xff; ++k) {
    accumulated += (colour * remaining + half) >> 15;
    remaining = (remaining * (scale - alpha) + half) >> 15;
  }
  return std::min(accumulated, scale) / double(scale);
}

SlabRecord measureSlab(double opacityPerUnit, double step) {
  RegistrationProbe box;
  for (auto& p : registrationProbes())
    if (p.name == "box") box = std::move(p);
  const VolumeGeometry& g = box.volume.geometry();
  TransferFunction tf;  // flat: every sample has the same opacity, white
  tf.addColor(-1000, {1, 1, 1});
  tf.addColor(1000, {1, 1, 1});
  tf.addOpacity(-1000, opacityPerUnit);
  tf.addOpacity(1000, opacityPerUnit);
  RenderRequest request;
  request.width = request.height = 64;
  request.view = box.view;  // anterior, parallel: the centre ray crosses the box along j
  request.step = step;
  request.jitter = false;
  request.earlyTermination = 1.0;
  SlabRecord r;
  r.opacityPerMm = opacityPerUnit;
  r.step = step;
  r.lengthMm = (g.dimensions[1] - 1) * g.spacing[1];
  const double tau = -std::log1p(-opacityPerUnit) / tf.unitDistanceMm();
  r.exact = -std::expm1(-tau * r.lengthMm);
  const double stepMm = step * std::min({g.spacing[0], g.spacing[1], g.spacing[2]});
  r.fixedPointModel = fixedPointSlab(opacityPerUnit, tf.unitDistanceMm(), stepMm, r.lengthMm);
  request.mapper = "hwrc";
  r.hwrc = renderTimed(box.volume, tf, request).image.pixel(32, 32)[0];
  request.mapper = "vtk-cpu";
  r.vtkCpuRays = renderVtkCpuImages(box.volume, tf, request).rays.pixel(32, 32)[0];
  return r;
}

std::string SlabRecord::toJson() const {
  return nlohmann::json{{"suite", "floors"},
                        {"kind", "slab"},
                        {"opacity_per_mm", opacityPerMm},
                        {"step", step},
                        {"length_mm", lengthMm},
                        {"exact", exact},
                        {"hwrc", hwrc},
                        {"vtk_cpu_rays", vtkCpuRays},
                        {"fixed_point_model", fixedPointModel}}
      .dump();
}

std::string SlabRecord::toText() const {
  char line[256];
  std::snprintf(line, sizeof line,
                "slab  opacity %.4f/mm step %-6.3g exact %7.3f  hwrc %+7.3f  vtk-cpu rays %+7.3f  "
                "15-bit model %+7.3f  (/255, vs exact)",
                opacityPerMm, step, 255 * exact, 255 * (hwrc - exact), 255 * (vtkCpuRays - exact),
                255 * (fixedPointModel - exact));
  return line;
}

namespace {

// One data set against its reference: hwrc at three early terminations, vtk-gpu, and one
// vtk-cpu render measured five ways, at every step.
void measureFloors(const FloorSuiteConfig& config, const BenchmarkDataset& dataset,
                   FloorSuiteResult& result, const std::function<void(const FloorRecord&)>& onFloor,
                   const std::function<void(const std::string&)>& progress) {
  static const std::vector<FloorVariant> variants = {
      {"hwrc", "ert 0.998 (default)", kDefaultEarlyTermination},
      {"hwrc", "ert 1-1/255 (vtk-gpu's)", kVtkGpuEarlyTermination},
      {"hwrc", "ert 1-255/32767 (vtk-cpu's)", kVtkCpuEarlyTermination},
      {"vtk-gpu", "as displayed", kDefaultEarlyTermination}};
  progress("loading " + dataset.name + " (" + dataset.input + ")");
  const PhaseSeries series = loadSeries(dataset.input);
  const Volume& volume = series.phase(0).volume;
  const TransferFunction tf = transferFunctionPreset(config.preset);
  RenderRequest request;
  request.width = config.width;
  request.height = config.height;
  request.view = config.view;
  request.jitter = false;  // the reference and VTK's mappers (as set up here) do not jitter
  request.mapper = "reference";
  progress(dataset.name + ": reference");
  const RgbaImage reference = renderImage(volume, tf, request);
  const auto emit = [&](const std::string& mapper, const std::string& variant, double step,
                        const ImageError& e, double ms) {
    result.floors.push_back({dataset.name + "/" + config.preset, mapper, variant, step,
                             config.width, config.height, e.rmse, e.maxAbs, ms, e.pixels});
    onFloor(result.floors.back());
  };
  for (double step : config.steps) {
    request.step = step;
    for (const auto& v : variants) {
      progress(dataset.name + ": " + v.mapper + " " + v.variant + " step " + std::to_string(step));
      request.mapper = v.mapper;
      request.earlyTermination = v.earlyTermination;
      const RenderResult r = renderTimed(volume, tf, request);
      emit(v.mapper, v.variant, step, ImageError::footprint(r.image.quantized8(), reference),
           r.milliseconds);
    }
    progress(dataset.name + ": vtk-cpu step " + std::to_string(step));
    request.mapper = "vtk-cpu";
    const VtkCpuImages cpu = renderVtkCpuImages(volume, tf, request);
    const double ms = cpu.displayed.milliseconds;
    const RgbaImage rays = cpu.rays.quantized8();
    emit("vtk-cpu", "as displayed", step, ImageError::footprint(cpu.displayed.image, reference),
         ms);
    emit(kVtkCpuRays, "ray image", step, ImageError::footprint(rays, reference), ms);
    emit(kVtkCpuRays, "ray image, no dropped rays", step,
         ImageError::masked(rays, reference, footprintWithoutDroppedRays(rays, reference)), ms);
    // Not against the reference: how well the display model explains the window's image.
    emit("vtk-cpu", "displayed vs ray image", step,
         ImageError::footprint(cpu.displayed.image, rays), ms);
    emit("vtk-cpu", "displayed vs display model", step,
         ImageError::footprint(cpu.displayed.image, cpu.modelled.quantized8()), ms);
  }
}

}  // namespace

FloorSuiteResult runFloorSuite(const FloorSuiteConfig& config,
                               const std::function<void(const ProbeRecord&)>& onProbe,
                               const std::function<void(const SlabRecord&)>& onSlab,
                               const std::function<void(const FloorRecord&)>& onFloor,
                               const std::function<void(const std::string&)>& progress) {
  std::vector<std::string> mappers = config.mappers;
  if (mappers.empty()) {
    mappers = mapperNames();
    mappers.push_back(kVtkCpuRays);
  }
  for (const auto& m : mappers)
    if (!mapperTable().count(m) && m != kVtkCpuRays)
      throw std::invalid_argument("bench: unknown mapper '" + m + "'");
  FloorSuiteResult result;
  const auto probes = registrationProbes();
  for (int size : config.probeSizes)
    for (const auto& probe : probes)
      for (const auto& mapper : mappers) {
        progress("probe " + probe.name + " " + std::to_string(size) + "px: " + mapper);
        result.probes.push_back(measureProbe(probe, mapper, size, config.probeStep));
        onProbe(result.probes.back());
      }
  for (double opacity : config.slabOpacities)
    for (double step : config.steps) {
      progress("slab opacity " + std::to_string(opacity) + " step " + std::to_string(step));
      result.slabs.push_back(measureSlab(opacity, step));
      onSlab(result.slabs.back());
    }
  for (const auto& dataset : config.datasets) {
    const bool generated = dataset.input.rfind("phantom:", 0) == 0;
    if (!generated && !std::filesystem::exists(dataset.input)) {
      progress(dataset.name + ": " + dataset.input + " not found, not measured");
      continue;
    }
    measureFloors(config, dataset, result, onFloor, progress);
  }
  return result;
}

}  // namespace cardio
