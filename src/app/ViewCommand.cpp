// `cardio4d view [INPUT]`: the workstation window on a 4D series (the built-in phantom by
// default), or a few phases rendered offscreen to PNG when there is no window to open.
#include <iostream>
#include <memory>
#include <optional>
#include <set>
#include <sstream>

#include "ArgParser.h"
#include "NanOption.h"
#include "Command.h"
#include "SizeOption.h"
#include "StudyName.h"
#include "ViewHeadless.h"
#include "ecg/BeatDetector.h"
#include "ecg/LiveGating.h"
#include "io/ecg/OpenEcgSource.h"
#include "io/volume/SeriesLoader.h"
#include "core/raycast/VoiStepPolicy.h"
#include "io/export/WorkspaceFile.h"
#include "render/CardiacScene.h"
#ifdef CARDIO4D_HAVE_GUI
#include "ViewerWindow.h"
#include "core/workspace/InputScript.h"
#endif

namespace cardio {
namespace {

constexpr const char* usage =
    "usage: cardio4d view [INPUT] [--stereo MODE] [--headless] [--out DIR] [--frames N]\n"
    "                     [--size WxH] [--mapper NAME] [--exit-after-frames N]\n"
    "                     [--nan replace|refuse] [--ecg SOURCE [--gating delayed|predictive]\n"
    "                     [--detector paper|pan-tompkins]] [--exit-after-seconds S]\n"
    "                     [--screenshot FILE.png] [--layout 2x2|1x3|single] [--script FILE]\n"
    "                     [--screenshot-at-end FILE.png] [--state-json FILE]\n"
    "                     [--workspace FILE]\n"
    "                     [--function lv|rv] [--voi BOX|FRACTION] [--render-scale auto|S]\n"
    "  INPUT        a 4D series or phantom:[key=value,...] (default phantom:)\n"
    "  --stereo     quad|anaglyph|side-by-side|interlaced|off (default off): quad-buffer for\n"
    "               shutter glasses (mono, with a message, where the display has no stereo\n"
    "               visual), red-cyan anaglyph, side by side for 3D monitors, row-interlaced\n"
    "               for passive polarised monitors; the panel switches it (docs/STEREO.md)\n"
    "  --headless   render phases offscreen to PNG instead of opening the window\n"
    "  --out DIR    where headless PNGs go (default ./cardio4d-view)\n"
    "  --frames N   headless: N phases evenly over R-R (default every phase)\n"
    "  --size WxH   window or image size (default 1200x900 window, 512x512 images)\n"
    "  --mapper     hwrc|vtk-gpu|softrc: our GPU raycaster (default), VTK's, or the CPU one\n"
    "               (softrc is used where the GL cannot run hwrc)\n"
    "  --exit-after-frames N  close the window after N frames, printing how many pixels of the\n"
    "               heart's screen footprint the last one drew (a check for scripts and tests)\n"
    "  --ecg        gate the heart to a live ECG source (synthetic:hr=72,..., file:PATH,\n"
    "               serial:DEVICE,..., usb:VID:PID; docs/ECG-SOURCES.md); the window only. When\n"
    "               the source stalls or disconnects the heart runs free at the last heart\n"
    "               rate until R peaks return. State changes and, on closing, a summary go to\n"
    "               stdout as 'gating: ...' lines\n"
    "  --gating     delayed (the paper: one cycle behind the ECG, default) or predictive\n"
    "  --detector   R-peak detector: paper (default) or pan-tompkins\n"
    "  --exit-after-seconds S  close the window after S seconds\n"
    "  --screenshot FILE.png  with --exit-after-*: the last frame, panels included, to FILE\n"
    "  --layout     the window's views: 2x2 (axial, coronal, sagittal, 3D; default), 1x3 (the\n"
    "               three MPR views in a column beside a large 3D view) or single (3D only);\n"
    "               a double click maximises a view (docs/WORKSTATION.md)\n"
    "  --script FILE  replay recorded input (wait, move, click, double-click, drag, scroll,\n"
    "               key, screenshot; docs/WORKSTATION.md); the window closes at its end\n"
    "  --screenshot-at-end FILE.png  with --script or --exit-after-*: the last frame to FILE\n"
    "  --state-json FILE  on closing: the layout, planes, window/level and HU probe as JSON\n"
    "  --workspace FILE  the workspace to restore and save (default: the study's own,\n"
    "               $XDG_STATE_HOME/cardio4d/workspaces/KEY.json; docs/MEASUREMENTS.md)\n"
    "  --function   lv|rv: the function panel measures that chamber from an automatic seed as\n"
    "               the window opens (in the background) and prints 'function: ...' with EDV,\n"
    "               ESV, SV and EF on stdout when done (docs/FUNCTION.md); --exit-after-seconds\n"
    "               waits for it\n"
    "  --voi B      start with dynamic multiresolution (paper 3.4; n = 3, exact adjustment):\n"
    "               the box x0,y0,z0,x1,y1,z1 (world mm) or a centred box holding FRACTION of\n"
    "               the volume; the window shows it as a box widget (drag its handles)\n"
    "  --render-scale auto|S  hwrc's 3D view while the free-running cine plays or the camera\n"
    "               moves: auto (default) picks the resolution per axis, down to 0.25, that holds\n"
    "               the phase interval (rays cast into a reduced target, drawn upscaled); S fixes\n"
    "               it; full resolution when paused and still (docs/WORKSTATION.md)\n"
    "  --nan        NaN/Inf voxels of a float file: replace (default: the lowest finite value,\n"
    "               with a warning that counts them) or refuse (the file is not loaded)\n"
    "3D view: left-drag rotate, right-drag/wheel zoom, middle or shift+left pan;\n"
    "MPR views: left click moves the crosshair, drag a crosshair line to tilt the other planes,\n"
    "right-drag window (horizontal) and level (vertical), wheel or PageUp/PageDown scroll the\n"
    "slice, ctrl+wheel zoom; double click maximises/restores a view; with a VOI, left-drag a\n"
    "face handle in the 3D view moves the face, the centre handle (or shift) the box;\n"
    "keys: space pause/resume, left/right step a phase when paused, r reset the obliques,\n"
    "m next mapper, q/Esc quit\n";

const std::set<std::string> kStereoModes{"quad", "anaglyph", "side-by-side", "interlaced", "off"};

std::string stereoOption(const ArgParser& args) {
  const std::string mode = args.value("stereo", "off");
  if (!kStereoModes.count(mode))
    throw UsageError("unknown --stereo mode '" + mode +
                     "' (known: quad, anaglyph, side-by-side, interlaced, off)");
  return mode;
}

SceneMapper parseMapper(const std::string& name) {
  try {
    return parseSceneMapper(name);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("option --mapper: ") + e.what());
  }
}

int positiveInteger(const ArgParser& args, const std::string& name, int fallback) {
  const int n = args.integer(name, fallback);
  if (n < 1) throw UsageError("option --" + name + " expects a positive integer");
  return n;
}

GatingMode parseGating(const std::string& name) {
  if (name == "delayed") return GatingMode::Delayed;
  if (name == "predictive") return GatingMode::Predictive;
  throw UsageError("option --gating expects delayed or predictive, got '" + name + "'");
}

#ifdef CARDIO4D_HAVE_GUI
// Runs the window; false when none could be opened (the reason is on stderr).
bool runWindow(CardiacScene& scene, const ViewerWindowOptions& options, int& status) {
  try {
    ViewerWindow window(scene, options);
    status = window.run();
    return true;
  } catch (const NoWindowError& e) {
    std::cerr << "view: " << e.what() << ": rendering headless instead\n";
    return false;
  }
}
#endif

int runView(const std::vector<std::string>& argv) {
  ArgParser args(argv,
                 {"stereo",
                  "out",
                  "frames",
                  "size",
                  "exit-after-frames",
                  "exit-after-seconds",
                  "mapper",
                  "nan",
                  "ecg",
                  "gating",
                  "detector",
                  "screenshot",
                  "layout",
                  "script",
                  "screenshot-at-end",
                  "state-json",
                  "workspace",
                  "function",
                  "voi",
                  "render-scale"},
                 {"headless"});
  if (args.helpRequested()) {
    std::cout << usage;
    return 0;
  }
  if (args.positionals().size() > 1)
    throw UsageError("view takes one INPUT, got '" + args.positionals()[1] + "' as well");
  const std::string input = args.positionals().empty() ? "phantom:" : args.positionals()[0];
  const std::string stereo = stereoOption(args);
  const SceneMapper mapper = parseMapper(args.value("mapper", "hwrc"));
  const NanPolicy nan = nanOption(args);
  // A plain Size and a flag (GCC 12 misreads an optional<Size> here as maybe uninitialised).
  const bool sized = args.has("size");
  const Size size = sized ? parseSize(*args.value("size")) : Size{0, 0};
  HeadlessViewOptions headless;
  headless.outDir = args.value("out", headless.outDir);
  headless.frames = args.has("frames") ? positiveInteger(args, "frames", 1) : 0;
  if (sized) {
    headless.width = size.width;
    headless.height = size.height;
  }
  // Every option is checked before the (possibly long) load.
#ifdef CARDIO4D_HAVE_GUI
  ViewerWindowOptions window;
  if (sized) {
    window.width = size.width;
    window.height = size.height;
  }
  window.title = "cardio4d view - " + input;
  window.stereo = parseStereoMode(stereo);
  window.exitAfterFrames =
      args.has("exit-after-frames") ? positiveInteger(args, "exit-after-frames", 1) : 0;
  window.screenshot = args.value("screenshot", "");
  if (!window.screenshot.empty() && !args.has("exit-after-frames") &&
      !args.has("exit-after-seconds"))
    throw UsageError("--screenshot takes the last frame: give --exit-after-frames or -seconds");
  window.layout = args.value("layout", "2x2");
  if (window.layout != "2x2" && window.layout != "1x3" && window.layout != "single")
    throw UsageError("unknown --layout '" + window.layout + "' (known: 2x2, 1x3, single)");
  std::optional<InputScript> script;
  if (args.has("script")) script = InputScript::load(*args.value("script"));  // file:line: why
  window.script = script ? &*script : nullptr;
  window.screenshotAtEnd = args.value("screenshot-at-end", "");
  if (!window.screenshotAtEnd.empty() && !script && !args.has("exit-after-frames") &&
      !args.has("exit-after-seconds"))
    throw UsageError("--screenshot-at-end takes the last frame: give --script or --exit-after-*");
  window.stateJson = args.value("state-json", "");
  // The workspace: --workspace FILE, else the study's own (docs/MEASUREMENTS.md).
  window.study = studyName(input);
  window.workspace = args.has("workspace") ? *args.value("workspace")
                                           : WorkspaceFile::defaultPath(window.study).string();
  window.function = args.value("function", "");
  if (!window.function.empty() && window.function != "lv" && window.function != "rv")
    throw UsageError("option --function expects lv or rv, got '" + window.function + "'");
  if (args.has("headless") && args.has("function"))
    throw UsageError("--function measures in the window: not with --headless");
  if (args.has("exit-after-seconds")) {
    window.exitAfterSeconds = args.number("exit-after-seconds", 0);
    if (!(window.exitAfterSeconds > 0))
      throw UsageError("option --exit-after-seconds expects a positive number");
  }
  const std::string scale = args.value("render-scale", "auto");
  if (scale != "auto") {
    window.renderScale = args.number("render-scale", 0);
    if (!(window.renderScale > 0 && window.renderScale <= 1))
      throw UsageError("option --render-scale expects auto or a number in (0, 1], got '" + scale +
                       "'");
  }
  if (args.has("headless") && (script || !window.stateJson.empty()))
    throw UsageError("--script and --state-json drive the window: not with --headless");
#else
  if (args.has("script")) throw UsageError("--script needs the window, and this build has none");
  if (args.has("function"))
    throw UsageError(
        "--function needs the window, and this build has none (use cardio4d function)");
  if (args.has("ecg")) throw UsageError("--ecg needs the window, and this build has none");
  if (!args.has("headless")) std::cerr << "view: built without the window: rendering headless\n";
#endif
  LiveGatingOptions gatingOptions;
  gatingOptions.clock.mode = parseGating(args.value("gating", "delayed"));
  gatingOptions.detector = args.value("detector", "paper");
  makeBeatDetector(gatingOptions.detector, 360);  // a bad name is refused before the load
  if (args.has("ecg") && args.has("headless"))
    throw UsageError("--ecg gates the window: it does not go with --headless");
  if (!args.has("ecg") && (args.has("gating") || args.has("detector")))
    throw UsageError("--gating and --detector need --ecg SOURCE");
  // The source is opened (and a bad spec refused) before the load.
  std::unique_ptr<EcgSource> ecg = args.has("ecg") ? openEcgSource(*args.value("ecg")) : nullptr;
  if (!haveXDisplay())
    throw std::runtime_error(
        "no display: run under xvfb-run, e.g. xvfb-run -a cardio4d view --headless");

  // Shared with HWRC, which keeps every phase on the GPU: no second copy of the voxels.
  CardiacScene scene(std::make_shared<const PhaseSeries>(loadSeries(input, nan)));
  // The workstation opens on the heart alone (ribs, sternum and spine cropped away), shaded.
  scene.setCropToHeart(true);
  scene.setShading(true);
  scene.setMapper(mapper);
  if (const auto voi = args.value("voi")) {
    try {
      const auto [low, high] = VoiStepPolicy::parseVoi(*voi, scene.geometry());
      scene.setMultiresolution(VoiStepPolicy(low, high, 3, MultiresAdjust::Exact));
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("--voi: ") + e.what());
    }
  }
#ifdef CARDIO4D_HAVE_GUI
  std::unique_ptr<LiveGating> gating;
  if (ecg) {
    gatingOptions.clock.phases = scene.phaseCount();
    gatingOptions.fallbackHeartRateBpm = 60000.0 / scene.rrIntervalMs();
    gating = std::make_unique<LiveGating>(*ecg, gatingOptions);
    window.gating = gating.get();
  }
  int status = 0;
  if (!args.has("headless") && runWindow(scene, window, status)) return status;
  if (ecg) throw std::runtime_error("--ecg needs the window, which could not be opened");
#endif
  if (stereo != "off")
    std::cerr << "view: stereo " << stereo
              << " needs the window: rendering mono (render --stereo writes stereo images)\n";
  if (headless.frames > static_cast<int>(scene.phaseCount()))
    std::cerr << "view: " << input << " has " << scene.phaseCount() << " phases: rendering "
              << scene.phaseCount() << "\n";
  for (const std::string& path : renderHeadless(scene, headless)) std::cout << path << "\n";
  return 0;
}

}  // namespace

CARDIO4D_COMMAND("view", "the workstation: the beating heart, or --headless phase PNGs", runView);

}  // namespace cardio
