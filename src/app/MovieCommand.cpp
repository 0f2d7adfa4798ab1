// `cardio4d movie INPUT --out F.mp4|DIR/ ...`: R-R cycles of the beating heart, optionally with
// the camera orbiting it, rendered off screen frame by frame and written as an H.264 MP4 or a
// PNG sequence (docs/EXPORT.md).
#include <csignal>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <vtkCamera.h>
#include <vtkNew.h>
#include <vtkRenderer.h>

#include "ArgParser.h"
#include "Command.h"
#include "NanOption.h"
#include "SizeOption.h"
#include "ViewHeadless.h"
#include "io/export/MovieExport.h"
#include "io/export/MovieProbe.h"
#include "io/PresetLibrary.h"
#include "io/volume/SeriesLoader.h"
#include "render/CardiacScene.h"
#include "render/SceneSnapshot.h"

namespace cardio {
namespace {

const char* const kUsage =
    "usage: cardio4d movie INPUT --out F.mp4|DIR/ [--cycles N] [--hr BPM] [--fps F]\n"
    "                [--orbit DEGREES] [--size WxH] [--mapper hwrc|softrc|vtk-gpu]\n"
    "                [--tf PRESET] [--view az,el,zoom] [--crf Q] [--no-jitter] [--no-crop]\n"
    "                [--no-shading] [--nan replace|refuse] [--json]\n"
    "The heart as the workstation shows it: cropped to the heart, shaded (hwrc, vtk-gpu), over\n"
    "its gradient background.\n"
    "  --out        an .mp4 (H.264; width and height must be even) or a folder (a name ending\n"
    "               in '/' or an existing folder) for frame_00000.png, frame_00001.png, ...\n"
    "  --cycles N   R-R cycles the movie lasts (default 1; fractions allowed)\n"
    "  --hr BPM     the heart rate the heart beats at (default the series' own R-R)\n"
    "  --fps F      frames per second (default 25); frames = round(cycles * 60 / BPM * F)\n"
    "  --orbit D    turn the camera D degrees about the view-up axis over the movie (360: a\n"
    "               loop)\n"
    "  --size WxH   frame size (default 640x480)\n"
    "  --mapper     hwrc (default; blends the bracketing phases at every frame's cardiac time),\n"
    "               vtk-gpu or softrc (the nearer phase)\n"
    "  --tf PRESET  transfer function (default cardiac)\n"
    "  --view       azimuth,elevation,zoom of the start view about the heart (default 30,-20,1)\n"
    "  --crf Q      H.264 quality, libx264's constant rate factor 0-51 (default 20)\n"
    "  --no-jitter  no jittered ray starts\n"
    "  --no-crop    the whole volume (ribs, sternum, spine), not cropped to the heart's box\n"
    "  --no-shading no gradient shading\n"
    "  --json       print "
    "{\"frames\",\"width\",\"height\",\"fps\",\"duration_s\",\"bytes\",\"file\"}\n"
    "Progress goes to stderr. Ctrl-C (or SIGTERM) stops the export and removes what it wrote\n"
    "(the partial MP4 or the PNG frames so far), exit status 130 (143).\n";

volatile std::sig_atomic_t interrupted = 0;  // the signal that stopped the export, 0: none

void onInterrupt(int signal) { interrupted = signal; }

// SIGINT and SIGTERM set the flag the frame loop polls while this lives; the old handlers come
// back after.
class InterruptGuard {
 public:
  InterruptGuard()
      : previousInt_(std::signal(SIGINT, onInterrupt)),
        previousTerm_(std::signal(SIGTERM, onInterrupt)) {
    interrupted = 0;
  }
  ~InterruptGuard() {
    std::signal(SIGINT, previousInt_);
    std::signal(SIGTERM, previousTerm_);
  }

 private:
  void (*previousInt_)(int);
  void (*previousTerm_)(int);
};

double positive(const ArgParser& p, const std::string& name, double fallback) {
  const double v = p.number(name, fallback);
  if (!(v > 0)) throw UsageError("--" + name + " expects a positive number");
  return v;
}

std::uintmax_t bytesOf(const std::string& out) {
  namespace fs = std::filesystem;
  std::error_code error;
  if (!fs::is_directory(out)) return fs::file_size(out, error);
  std::uintmax_t total = 0;
  for (const auto& entry : fs::directory_iterator(out, error))
    if (entry.is_regular_file()) total += entry.file_size();
  return total;
}

struct MovieOptions {
  std::string out;
  MovieFormat format;
  MoviePlan plan;
  std::optional<double> heartRate;
  SceneMapper mapper = SceneMapper::Hwrc;
  ViewSpec view;
  bool jitter = true;
  bool crop = true;
  bool shading = true;
};

MovieOptions parseOptions(const ArgParser& p) {
  MovieOptions o;
  const auto out = p.value("out");
  if (!out) throw UsageError(std::string("--out F.mp4|DIR/ is required\n") + kUsage);
  o.out = *out;
  const bool sequence = isSequenceFolder(o.out);
  if (!sequence && std::filesystem::path(o.out).extension() != ".mp4")
    throw UsageError("--out " + o.out + ": give a .mp4 file or a folder ending in '/'");
  const Size size = parseSize(p.value("size", "640x480"), 16, 4096);
  if (!sequence && (size.width % 2 || size.height % 2))
    throw UsageError("--size " + *p.value("size") +
                     ": an MP4 (H.264, YUV 4:2:0) needs an even width and height");
  o.format.width = size.width;
  o.format.height = size.height;
  o.format.fps = positive(p, "fps", 25.0);
  o.format.crf = p.integer("crf", 20);
  if (o.format.crf < 0 || o.format.crf > 51) throw UsageError("--crf expects 0 to 51");
  o.plan.fps = o.format.fps;
  o.plan.cycles = positive(p, "cycles", 1.0);
  o.plan.orbitDegrees = p.number("orbit", 0.0);
  if (p.has("hr")) {
    o.heartRate = positive(p, "hr", 60.0);
    if (*o.heartRate < 20 || *o.heartRate > 300) throw UsageError("--hr expects 20 to 300 bpm");
  }
  try {
    o.mapper = parseSceneMapper(p.value("mapper", "hwrc"));
    if (const auto v = p.value("view")) o.view = ViewSpec::parse(*v);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  o.jitter = !p.has("no-jitter");
  o.crop = !p.has("no-crop");
  o.shading = !p.has("no-shading");
  return o;
}

void printProgress(const MovieExport& movie) {
  std::cerr << "\rmovie: frame " << movie.framesAdded() << "/" << movie.frameCount() << " ("
            << static_cast<int>(100 * movie.progress()) << " %)" << std::flush;
}

int runMovie(const std::vector<std::string>& args) {
  const ArgParser p(
      args, {"out", "cycles", "hr", "fps", "orbit", "size", "mapper", "tf", "view", "crf", "nan"},
      {"json", "no-jitter", "no-crop", "no-shading"});
  if (p.helpRequested()) {
    std::cout << kUsage;
    return 0;
  }
  if (p.positionals().size() != 1) throw UsageError(std::string("need one INPUT\n") + kUsage);
  MovieOptions o = parseOptions(p);
  const TransferFunction tf = transferFunctionPreset(p.value("tf", "cardiac"));
  if (!haveXDisplay())
    throw std::runtime_error("no display: run under xvfb-run (offscreen VTK needs X)");

  // From here on Ctrl-C is the export's to handle: nothing half-written is left behind.
  const InterruptGuard guard;
  auto series = std::make_shared<const PhaseSeries>(loadSeries(p.positionals()[0], nanOption(p)));
  o.plan.rrSeconds = o.heartRate ? 60.0 / *o.heartRate : series->rrIntervalMs() / 1000.0;
  if (interrupted) return 128 + interrupted;  // during the load: nothing written yet
  // The output is opened once the plan is known: a bad path fails before any rendering.
  MovieExport movie(o.plan, openFrameSink(o.out, o.format));
  CardiacScene scene(series, tf);
  scene.setMapper(o.mapper);
  scene.setJitter(o.jitter);
  scene.setCropToHeart(o.crop);
  scene.setShading(o.shading);
  scene.resetCamera(o.view);
  vtkNew<vtkCamera> start;
  start->DeepCopy(scene.renderer()->GetActiveCamera());
  SceneSnapshot snapshot(scene, o.format.width, o.format.height);
  if (!snapshot.notice().empty()) std::cerr << "movie: " << snapshot.notice() << "\n";

  while (!movie.done()) {
    if (interrupted) {
      movie.cancel();
      std::cerr << "\nmovie: cancelled at frame " << movie.framesAdded() << " of "
                << movie.frameCount() << "; removed " << o.out << "\n";
      return 128 + interrupted;  // the shell's convention: 130 for Ctrl-C, 143 for SIGTERM
    }
    vtkCamera* camera = scene.renderer()->GetActiveCamera();
    camera->DeepCopy(start);
    camera->Azimuth(movie.nextAzimuth());  // about the view-up axis through the focal point
    scene.showCardiacTime(movie.nextCardiacTime());
    movie.addFrame(snapshot.render());
    printProgress(movie);
  }
  std::cerr << "\n";

  nlohmann::json j = {{"file", o.out},           {"frames", movie.frameCount()},
                      {"width", o.format.width}, {"height", o.format.height},
                      {"fps", o.format.fps},     {"duration_s", movie.frameCount() / o.format.fps},
                      {"bytes", bytesOf(o.out)}, {"mapper", sceneMapperName(scene.mapper())}};
  if (!isSequenceFolder(o.out)) {
    // What the file holds, read back: the numbers a player sees.
    const MovieProbe probe = MovieProbe::read(o.out);
    j["frames"] = probe.frames;
    j["width"] = probe.width;
    j["height"] = probe.height;
    j["fps"] = probe.fps;
    j["duration_s"] = probe.durationS;
    j["codec"] = probe.codec;
  }
  if (p.has("json")) {
    std::cout << j.dump() << "\n";
    return 0;
  }
  std::cout << "movie: " << j["frames"] << " frames, " << o.format.width << "x" << o.format.height
            << " at " << j["fps"].get<double>() << " fps, " << j["duration_s"].get<double>()
            << " s, " << j["bytes"] << " bytes -> " << o.out << "\n";
  return 0;
}

}  // namespace

CARDIO4D_COMMAND("movie", "cine or orbit movie of the beating heart (MP4 or PNG frames)", runMovie);

}  // namespace cardio
