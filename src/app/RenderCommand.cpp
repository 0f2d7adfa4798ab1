// `cardio4d render INPUT --out FILE.png|.exr ...`: one frame of one phase, or of one cardiac
// time, by any mapper.
#include <iostream>
#include <optional>
#include <nlohmann/json.hpp>

#include "ArgParser.h"
#include "NanOption.h"
#include "Command.h"
#include "io/ImageFile.h"
#include "io/SeriesLoader.h"
#include "render/OffscreenRender.h"
#include "io/PresetLibrary.h"

namespace cardio {

namespace {

const char* kUsage =
    "usage: cardio4d render INPUT --out FILE.png|.exr [--phase K | --time T] [--mapper M]\n"
    "                [--step S] [--size WxH] [--view azimuth,elevation,zoom[,parallel]]\n"
    "                [--tf PRESET] [--blend composite|mip|minip] [--ert OPACITY] [--no-jitter]\n"
    "                [--repeats N] [--nan replace|refuse] [--json]\n"
    "                [--voi x0,y0,z0,x1,y1,z1|FRACTION [--multires-n N]\n"
    "                 [--multires-adjust exact|lambda|none] [--lambda L]]\n"
    "  --mapper M  hwrc, softrc (default), reference, exact, vtk-gpu, vtk-cpu or 3dtm;\n"
    "              exact ignores --step, --ert and --no-jitter (it has no step)\n"
    "  --phase K   phase K of the series (default 0)\n"
    "  --time T    cardiac time T, a fraction of R-R in [0, 1): hwrc blends the two phases\n"
    "              bracketing it (temporal interpolation); the other mappers render the\n"
    "              nearer phase and say so on stderr\n"
    "  --nan       NaN/Inf voxels of a float file: replace (default: the lowest finite value,\n"
    "              with a warning that counts them) or refuse (the file is not loaded)\n"
    "  --voi B     dynamic multiresolution (hwrc, softrc; paper 3.4): the box B (world mm) or\n"
    "              a box centred on the volume holding FRACTION of it is sampled at --step,\n"
    "              the context at N times it (--multires-n, default 3), its opacity adjusted\n"
    "              (--multires-adjust: exact, the default; lambda, the paper's eq. 9 factor\n"
    "              --lambda, default 1.9; none, uncorrected as the paper's Fig. 12(a))\n";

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

void parseSize(const std::string& text, int& width, int& height) {
  const auto x = text.find('x');
  std::size_t usedW = 0, usedH = 0;
  try {
    if (x != std::string::npos) {
      width = std::stoi(text.substr(0, x), &usedW);
      height = std::stoi(text.substr(x + 1), &usedH);
    }
  } catch (const std::exception&) {
    usedW = 0;
  }
  if (x == std::string::npos || usedW != x || usedH != text.size() - x - 1 || width <= 0 ||
      height <= 0 || width > 16384 || height > 16384)
    throw UsageError("bad --size '" + text + "' (expected WxH, e.g. 400x400)");
}

int runRender(const std::vector<std::string>& args) {
  const ArgParser p(args,
                    {"out", "phase", "time", "mapper", "step", "size", "view", "tf", "blend",
                     "repeats", "ert", "nan", "voi", "multires-n", "multires-adjust", "lambda"},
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
  parseSize(p.value("size", "400x400"), request.width, request.height);
  if (const auto view = p.value("view")) request.view = ViewSpec::parse(*view);
  request.blend = parseBlendMode(p.value("blend", "composite"));
  request.repeats = p.integer("repeats", 1);
  request.earlyTermination = p.number("ert", request.earlyTermination);
  if (!(request.earlyTermination > 0 && request.earlyTermination <= 1))
    throw UsageError("--ert expects an opacity in (0, 1]");
  request.jitter = !p.has("no-jitter");
  const TransferFunction tf = transferFunctionPreset(p.value("tf", "cardiac"));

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
  writeImage(result.image, *out);
  if (p.has("json")) {
    nlohmann::json j = {
        {"mapper", request.mapper},
        {"step", result.step},
        {"size", std::to_string(request.width) + "x" + std::to_string(request.height)},
        {"ms", result.milliseconds},
        {"phase", request.cardiacTime ? nlohmann::json(nullptr) : nlohmann::json(phase)},
        {"time",
         request.cardiacTime ? nlohmann::json(*request.cardiacTime) : nlohmann::json(nullptr)},
        {"output", *out}};
    std::cout << j.dump() << "\n";
  } else {
    std::cout << request.mapper << ": " << request.width << "x" << request.height << " in "
              << result.milliseconds << " ms -> " << *out << "\n";
  }
  return 0;
}

}  // namespace

CARDIO4D_COMMAND("render", "render one phase to PNG/EXR with any mapper", runRender);

}  // namespace cardio
