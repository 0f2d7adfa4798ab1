// `cardio4d render INPUT --out FILE.png|.exr ...`: one frame of one phase, or of one cardiac
// time, by any mapper.
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ArgParser.h"
#include "NanOption.h"
#include "Command.h"
#include "SizeOption.h"
#include "io/export/ImageFile.h"
#include "io/volume/SeriesLoader.h"
#include "core/raycast/StereoComposer.h"
#include "render/OffscreenRender.h"
#include "io/PresetLibrary.h"

namespace cardio {

namespace {

const char* kUsage =
    "usage: cardio4d render INPUT --out FILE.png|.exr [--phase K | --time T] [--mapper M]\n"
    "                [--step S] [--size WxH] [--view azimuth,elevation,zoom[,parallel]]\n"
    "                [--tf PRESET] [--blend composite|mip|minip] [--ert OPACITY] [--no-jitter]\n"
    "                [--repeats N] [--nan replace|refuse] [--render-scale S] [--json]\n"
    "                [--voi x0,y0,z0,x1,y1,z1|FRACTION [--multires-n N]\n"
    "                 [--multires-adjust exact|lambda|none] [--lambda L]]\n"
    "                [--stereo OUTPUT [--stereo-preset paper|physical] [--eye-separation MM]\n"
    "                 [--focal MM]]\n"
    "  --mapper M  hwrc, softrc (default), reference, exact, vtk-gpu, vtk-cpu or 3dtm;\n"
    "              exact ignores --step, --ert and --no-jitter (it has no step)\n"
    "  --phase K   phase K of the series (default 0)\n"
    "  --time T    cardiac time T, a fraction of R-R in [0, 1): hwrc blends the two phases\n"
    "              bracketing it (temporal interpolation); the other mappers render the\n"
    "              nearer phase and say so on stderr\n"
    "  --render-scale S  hwrc: cast the rays at S times the resolution per axis, (0, 1],\n"
    "              and draw them upscaled (linear filtering), as the ECG gating does where\n"
    "              the largest step misses the frame budget\n"
    "  --nan       NaN/Inf voxels of a float file: replace (default: the lowest finite value,\n"
    "              with a warning that counts them) or refuse (the file is not loaded)\n"
    "  --voi B     dynamic multiresolution (hwrc, softrc; paper 3.4): the box B (world mm) or\n"
    "              a box centred on the volume holding FRACTION of it is sampled at --step,\n"
    "              the context at N times it (--multires-n, default 3), its opacity adjusted\n"
    "              (--multires-adjust: exact, the default; lambda, the paper's eq. 9 factor\n"
    "              --lambda, default 1.9; none, uncorrected as the paper's Fig. 12(a))\n"
    "  --stereo    both eyes of the stereo rig (docs/STEREO.md) with one mapper: left, right,\n"
    "              anaglyph (red-cyan, Dubois), sbs (two WxH eyes side by side, 2W wide),\n"
    "              sbs-half (each eye squeezed to W/2, W wide), interlaced (rows, top row\n"
    "              left), or pair\n"
    "              (FILE-left.EXT and FILE-right.EXT)\n"
    "  --stereo-preset  physical (default: eyes --eye-separation apart, default 65 mm, zero\n"
    "              parallax at --focal mm, default the volume centre) or paper (section 3.5's\n"
    "              frusta from the clipping range; the two mm options do not apply)\n";

// The multiresolution options, resolved against the volume's box; none without --voi.
std::optional<VoiStepPolicy> multiresOption(const ArgParser& p, const VolumeGeometry& geometry) {
  if (!p.has("voi")) {
    for (const char* option : {"multires-n", "multires-adjust", "lambda"})
      if (p.has(option)) throw UsageError(std::string("--") + option + " needs --voi");
    return std::nullopt;
  }
  const MultiresAdjust adjust = parseMultiresAdjust(p.value("multires-adjust", "exact"));
  if (p.has("lambda") && adjust != MultiresAdjust::Lambda)
    throw UsageError("--lambda is the factor of --multires-adjust lambda");
  const auto [low, high] = VoiStepPolicy::parseVoi(*p.value("voi"), geometry);
  return VoiStepPolicy(low, high, p.integer("multires-n", 3), adjust,
                       p.number("lambda", VoiStepPolicy::kPaperLambda));
}

// FILE.EXT -> FILE-suffix.EXT
std::string suffixed(const std::string& path, const std::string& suffix) {
  const auto dot = path.rfind('.');
  const auto slash = path.rfind('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
    return path + "-" + suffix;
  return path.substr(0, dot) + "-" + suffix + path.substr(dot);
}

struct StereoChoice {
  std::string output;  // a StereoComposer name or "pair"
  StereoSettings settings;
};

std::optional<StereoChoice> parseStereo(const ArgParser& p) {
  for (const char* option : {"stereo-preset", "eye-separation", "focal"})
    if (p.has(option) && !p.has("stereo"))
      throw UsageError(std::string("--") + option + " needs --stereo OUTPUT");
  if (!p.has("stereo")) return std::nullopt;
  StereoChoice choice;
  choice.output = *p.value("stereo");
  if (choice.output != "pair") {
    try {
      StereoComposer::parse(choice.output);
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("--stereo: ") + e.what() + " or pair");
    }
  }
  try {
    choice.settings.preset = parseStereoPreset(p.value("stereo-preset", "physical"));
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--stereo-preset: ") + e.what());
  }
  if (choice.settings.preset == StereoPreset::Paper && (p.has("eye-separation") || p.has("focal")))
    throw UsageError("--eye-separation and --focal belong to --stereo-preset physical");
  choice.settings.physical.eyeSeparationMm = p.number("eye-separation", 65.0);
  choice.settings.physical.focalMm = p.number("focal", 0.0);
  if (!(choice.settings.physical.eyeSeparationMm > 0))
    throw UsageError("--eye-separation expects a positive number of mm");
  if (p.has("focal") && !(choice.settings.physical.focalMm > 0))
    throw UsageError("--focal expects a positive number of mm");
  return choice;
}

// The stereo output of `result` (both eyes) written to `out`; returns the files written.
std::vector<std::string> writeStereo(const RenderResult& result, const std::string& output,
                                     const std::string& out) {
  if (output == "pair") {
    writeImage(result.image, suffixed(out, "left"));
    writeImage(result.rightEye, suffixed(out, "right"));
    return {suffixed(out, "left"), suffixed(out, "right")};
  }
  writeImage(StereoComposer::compose(StereoComposer::parse(output), result.image, result.rightEye),
             out);
  return {out};
}

int runRender(const std::vector<std::string>& args) {
  const ArgParser p(args,
                    {"out",
                     "phase",
                     "time",
                     "mapper",
                     "step",
                     "size",
                     "view",
                     "tf",
                     "blend",
                     "repeats",
                     "ert",
                     "nan",
                     "voi",
                     "multires-n",
                     "multires-adjust",
                     "lambda",
                     "stereo",
                     "stereo-preset",
                     "eye-separation",
                     "focal",
                     "render-scale"},
                    {"json", "no-jitter"});
  if (p.helpRequested()) {
    std::cout << kUsage;
    return 0;
  }
  if (p.positionals().size() != 1) throw UsageError(std::string("need one INPUT\n") + kUsage);
  const auto out = p.value("out");
  if (!out) throw UsageError(std::string("--out FILE is required\n") + kUsage);

  RenderRequest request;
  request.mapper = p.value("mapper", "softrc");
  if (!mapperTable().count(request.mapper)) {
    std::string known;
    for (const auto& name : mapperNames()) known += " " + name;
    throw UsageError("unknown --mapper '" + request.mapper + "' (known:" + known + ")");
  }
  request.step = p.number("step", request.step);
  const Size size = parseSize(p.value("size", "400x400"), 1, 16384);
  request.width = size.width;
  request.height = size.height;
  if (const auto view = p.value("view")) request.view = ViewSpec::parse(*view);
  request.blend = parseBlendMode(p.value("blend", "composite"));
  request.repeats = p.integer("repeats", 1);
  request.earlyTermination = p.number("ert", request.earlyTermination);
  if (!(request.earlyTermination > 0 && request.earlyTermination <= 1))
    throw UsageError("--ert expects an opacity in (0, 1]");
  request.jitter = !p.has("no-jitter");
  request.renderScale = p.number("render-scale", 1.0);
  if (!(request.renderScale > 0 && request.renderScale <= 1))
    throw UsageError("--render-scale expects a scale in (0, 1]");
  const TransferFunction tf = transferFunctionPreset(p.value("tf", "cardiac"));
  const std::optional<StereoChoice> stereo = parseStereo(p);
  if (stereo) {
    if (request.view.parallel)
      throw UsageError("--stereo needs a perspective view: drop ',parallel' from --view");
    request.stereo = stereo->settings;
    if (stereo->output != "pair") {
      try {
        StereoComposer::checkWidth(StereoComposer::parse(stereo->output), request.width);
      } catch (const std::invalid_argument& e) {
        throw UsageError(std::string("--size: ") + e.what());
      }
    }
  }

  if (p.has("phase") && p.has("time"))
    throw UsageError(std::string("give --phase or --time, not both\n") + kUsage);
  if (p.has("time")) {
    const double t = p.number("time", 0.0);
    if (!(t >= 0.0 && t < 1.0))
      throw UsageError("--time expects a fraction of R-R in [0, 1), not " + *p.value("time"));
    request.cardiacTime = t;
  }

  const PhaseSeries series = loadSeries(p.positionals()[0], nanOption(p));
  request.multires = multiresOption(p, series.phase(0).volume.geometry());
  const int phase = p.integer("phase", 0);
  if (phase < 0 || static_cast<std::size_t>(phase) >= series.size())
    throw UsageError("--phase " + std::to_string(phase) + " out of range: " + p.positionals()[0] +
                     " has " + std::to_string(series.size()) + " phase(s)");

  if (request.cardiacTime && request.mapper != "hwrc")
    std::cerr << "note: " << request.mapper << " has no temporal interpolation: --time "
              << *request.cardiacTime << " renders the nearer phase "
              << nearerPhase(series, *request.cardiacTime) << "\n";
  const RenderResult result = renderSeries(series, phase, tf, request);
  const std::vector<std::string> written =
      stereo ? writeStereo(result, stereo->output, *out) : std::vector<std::string>{*out};
  if (!stereo) writeImage(result.image, *out);
  if (p.has("json")) {
    nlohmann::json j = {
        {"mapper", request.mapper},
        {"step", result.step},
        {"size", std::to_string(request.width) + "x" + std::to_string(request.height)},
        {"ms", result.milliseconds},
        {"phase", request.cardiacTime ? nlohmann::json(nullptr) : nlohmann::json(phase)},
        {"time",
         request.cardiacTime ? nlohmann::json(*request.cardiacTime) : nlohmann::json(nullptr)},
        {"output", written.size() == 1 ? nlohmann::json(written[0]) : nlohmann::json(written)},
        {"stereo", stereo ? nlohmann::json(stereo->output) : nlohmann::json(nullptr)}};
    std::cout << j.dump() << "\n";
  } else {
    std::cout << request.mapper << ": " << request.width << "x" << request.height
              << (stereo ? " per eye, both eyes" : "") << " in " << result.milliseconds << " ms ->";
    for (const std::string& file : written) std::cout << " " << file;
    std::cout << "\n";
  }
  return 0;
}

}  // namespace

CARDIO4D_COMMAND("render", "render one phase to PNG/EXR with any mapper", runRender);

}  // namespace cardio
