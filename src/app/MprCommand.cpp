// `cardio4d mpr INPUT --plane ... --out F.png|F.exr|F.mha`: one multiplanar reformat (a thin
// plane or a thick slab) of one phase or one cardiac time, on the CPU or the GPU (docs/MPR.md).
#include <algorithm>
#include <cmath>
#include <iostream>
#include <optional>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "ArgParser.h"
#include "Command.h"
#include "SizeOption.h"
#include "NanOption.h"
#include "core/mpr/Reslicer.h"
#include "core/raycast/RgbaImage.h"
#include "io/volume/HeaderText.h"
#include "io/export/ImageFile.h"
#include "io/volume/SeriesLoader.h"
#include "io/volume/SliceMetaImageFile.h"
#include "render/GpuReslicer.h"
#include "render/OffscreenContext.h"
#include "render/PhaseTextureSet.h"

#include <vtkImageData.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkTextureObject.h>

namespace cardio {

namespace {

const char* kUsage =
    "usage: cardio4d mpr INPUT --plane axial|coronal|sagittal|NX,NY,NZ --out F.png|F.exr|F.mha\n"
    "                [--at X,Y,Z] [--size WxH] [--spacing MM] [--slab MM --mode M]\n"
    "                [--phase K | --time T] [--window W,L] [--interp nearest|linear] [--gpu]\n"
    "                [--nan replace|refuse] [--json]\n"
    "  --plane     a named plane in the radiological convention, or an oblique plane's normal\n"
    "              (LPS), tilted from the named plane nearest it (docs/MPR.md)\n"
    "  --at        the plane's centre in world (LPS) mm (default: the volume's centre)\n"
    "  --size      pixels (default 512x512); --spacing mm per pixel (default: the smallest\n"
    "              voxel spacing)\n"
    "  --slab      slab thickness in mm along the normal; --mode thin, mip (default with\n"
    "              --slab), minip or mean\n"
    "  --phase K   phase K (default 0); --time T: cardiac time T in [0, 1) of R-R, the two\n"
    "              phases bracketing it blended\n"
    "  --window    W,L in HU for the PNG (default 400,40); EXR (HU in R, G, B; alpha 1 inside\n"
    "              the volume, 0 on padding) and MHA (float HU, the plane's geometry) are not\n"
    "              windowed\n"
    "  --gpu       reslice with the GLSL shader through the resident phase textures\n"
    "  outside the volume is padding, -1024 HU; --json prints the plane and HU statistics\n"
    "  (mean, sd, min, max over the pixels inside the volume)\n";

std::vector<double> numberList(const std::string& text, std::size_t count, const char* option) {
  std::vector<double> values;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    std::size_t used = 0;
    double v = 0;
    try {
      v = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != item.size() || !std::isfinite(v))
      throw UsageError(std::string("bad ") + option + " '" + text + "' (expected " +
                       std::to_string(count) + " comma-separated numbers)");
    values.push_back(v);
  }
  if (values.size() != count)
    throw UsageError(std::string("bad ") + option + " '" + text + "' (expected " +
                     std::to_string(count) + " comma-separated numbers)");
  return values;
}

ReslicePlane planeFrom(const ArgParser& p, const VolumeGeometry& g) {
  const std::string name = p.value("plane", "axial");
  const Size size = parseSize(p.value("size", "512x512"), 1, 16384);
  const int width = size.width, height = size.height;
  const double spacing = p.number("spacing", std::min({g.spacing[0], g.spacing[1], g.spacing[2]}));
  if (!(spacing > 0)) throw UsageError("--spacing must be positive");
  Vec3 centre = g.voxelToWorld(
      {0.5 * (g.dimensions[0] - 1), 0.5 * (g.dimensions[1] - 1), 0.5 * (g.dimensions[2] - 1)});
  if (const auto at = p.value("at")) {
    const auto c = numberList(*at, 3, "--at");
    centre = {c[0], c[1], c[2]};
  }
  if (name == "axial" || name == "coronal" || name == "sagittal")
    return ReslicePlane::named(name, centre, spacing, width, height);
  if (name.find(',') == std::string::npos)
    throw UsageError("bad --plane '" + name + "' (axial, coronal, sagittal or NX,NY,NZ)");
  const auto n = numberList(name, 3, "--plane");
  if (n[0] == 0 && n[1] == 0 && n[2] == 0)
    throw UsageError("bad --plane '" + name + "': the normal is zero");
  return ReslicePlane::oblique(centre, {n[0], n[1], n[2]}, spacing, width, height);
}

Reslicer::Options optionsFrom(const ArgParser& p) {
  Reslicer::Options o;
  o.interpolation = parseResliceInterpolation(p.value("interp", "linear"));
  o.slabMm = p.number("slab", 0.0);
  o.mode = parseSlabMode(p.value("mode", p.has("slab") ? "mip" : "thin"));
  if (o.mode != SlabMode::Thin && !(o.slabMm > 0))
    throw UsageError("--mode " + slabModeName(o.mode) + " needs --slab MM > 0");
  return o;
}

RgbaImage windowed(const SliceImage& s, double width, double level) {
  RgbaImage image(s.width(), s.height());
  for (int y = 0; y < s.height(); ++y)
    for (int x = 0; x < s.width(); ++x) {
      const float g = float(std::clamp((s.at(x, y) - (level - 0.5 * width)) / width, 0.0, 1.0));
      float* px = image.pixel(x, y);
      px[0] = px[1] = px[2] = g;
      px[3] = 1;
    }
  return image;
}

RgbaImage huImage(const SliceImage& s) {
  RgbaImage image(s.width(), s.height());
  for (int y = 0; y < s.height(); ++y)
    for (int x = 0; x < s.width(); ++x) {
      float* px = image.pixel(x, y);
      px[0] = px[1] = px[2] = s.at(x, y);
      px[3] = s.inside(x, y) ? 1.0f : 0.0f;
    }
  return image;
}

void writeOutput(const SliceImage& s, const ReslicePlane& plane, const Reslicer::Options& o,
                 const ArgParser& p, const std::string& out) {
  if (HeaderText::endsWith(HeaderText::lower(out), ".mha")) {
    SliceMetaImageFile::write(s, plane, o.mode == SlabMode::Thin ? 0.0 : o.slabMm, out);
  } else if (HeaderText::endsWith(HeaderText::lower(out), ".exr")) {
    writeImage(huImage(s), out);
  } else {
    const auto wl = numberList(p.value("window", "400,40"), 2, "--window");
    if (!(wl[0] > 0)) throw UsageError("--window width must be positive");
    writeImage(windowed(s, wl[0], wl[1]), out);
  }
}

nlohmann::json vec(const Vec3& v) { return {v[0], v[1], v[2]}; }

int runMpr(const std::vector<std::string>& args) {
  const ArgParser p(args,
                    {"plane", "at", "size", "spacing", "slab", "mode", "phase", "time", "window",
                     "interp", "out", "nan"},
                    {"gpu", "json"});
  if (p.helpRequested()) {
    std::cout << kUsage;
    return 0;
  }
  if (p.positionals().size() != 1) throw UsageError(std::string("need one INPUT\n") + kUsage);
  const auto out = p.value("out");
  if (!out) throw UsageError(std::string("--out F.png|F.exr|F.mha is required\n") + kUsage);
  const std::string lower = HeaderText::lower(*out);
  if (!HeaderText::endsWith(lower, ".png") && !HeaderText::endsWith(lower, ".exr") &&
      !HeaderText::endsWith(lower, ".mha"))
    throw UsageError("--out " + *out + ": the extension must be .png, .exr or .mha");
  if (p.has("phase") && p.has("time"))
    throw UsageError(std::string("give --phase or --time, not both\n") + kUsage);
  const Reslicer::Options options = optionsFrom(p);

  auto series = std::make_shared<PhaseSeries>(loadSeries(p.positionals()[0], nanOption(p)));
  const ReslicePlane plane = planeFrom(p, series->geometry());
  const int phase = p.integer("phase", 0);
  if (phase < 0 || std::size_t(phase) >= series->size())
    throw UsageError("--phase " + std::to_string(phase) + " out of range: " + p.positionals()[0] +
                     " has " + std::to_string(series->size()) + " phase(s)");
  std::optional<double> time;
  if (p.has("time")) {
    time = p.number("time", 0.0);
    if (!(*time >= 0.0 && *time < 1.0))
      throw UsageError("--time expects a fraction of R-R in [0, 1), not " + *p.value("time"));
  }

  SliceImage slice;
  if (p.has("gpu")) {
    OffscreenContext context;
    PhaseTextureSet textures(series);
    GpuReslicer gpu(options);
    slice = time ? gpu.resliceTime(context.window(), textures, *time, plane)
                 : gpu.reslicePhase(context.window(), textures, phase, plane);
    gpu.release(context.window());
    textures.release(context.window());
  } else {
    const Reslicer cpu(options);
    slice =
        time ? cpu.reslice(*series, *time, plane) : cpu.reslice(series->phase(phase).volume, plane);
  }
  writeOutput(slice, plane, options, p, *out);

  const SliceImage::Statistics s = slice.statistics();
  if (p.has("json")) {
    const nlohmann::json j = {{"input", p.positionals()[0]},
                              {"output", *out},
                              {"plane",
                               {{"centre_mm", vec(plane.centre())},
                                {"normal", vec(plane.normal())},
                                {"right", vec(plane.right())},
                                {"up", vec(plane.up())},
                                {"pixel_0_0_mm", vec(plane.pixelCentre(0, 0))},
                                {"spacing_mm", {plane.spacingX(), plane.spacingY()}},
                                {"size", {plane.width(), plane.height()}}}},
                              {"slab_mm", options.mode == SlabMode::Thin ? 0.0 : options.slabMm},
                              {"mode", slabModeName(options.mode)},
                              {"interpolation", resliceInterpolationName(options.interpolation)},
                              {"path", p.has("gpu") ? "gpu" : "cpu"},
                              {"phase", time ? nlohmann::json(nullptr) : nlohmann::json(phase)},
                              {"time", time ? nlohmann::json(*time) : nlohmann::json(nullptr)},
                              {"padding_hu", options.padding},
                              {"hu",
                               {{"pixels_inside", s.count},
                                {"mean", s.mean},
                                {"sd", s.sd},
                                {"min", s.min},
                                {"max", s.max}}}};
    std::cout << j.dump() << "\n";
  } else {
    std::cout << "mpr: " << plane.describe() << ", " << s.count << " px inside, HU mean " << s.mean
              << " sd " << s.sd << " -> " << *out << "\n";
  }
  return 0;
}

}  // namespace

CARDIO4D_COMMAND("mpr", "one multiplanar reformat (thin or slab) to PNG/EXR/MHA", runMpr);

}  // namespace cardio
