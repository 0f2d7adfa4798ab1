#include "GateRealClock.h"

#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include <iostream>
#include <memory>
#include <stdexcept>

#include "ecg/LiveGating.h"
#include "ecg/PlaybackEcgSource.h"
#include "ecg/SyncError.h"
#include "io/ecg/OpenEcgSource.h"
#include "io/volume/SeriesLoader.h"
#include "render/CardiacScene.h"
#include "render/GatedDisplay.h"
#include "render/SharedXDisplay.h"

namespace cardio {
namespace {

// The truth on the acquisition clock of this run: the source's R peaks (and PVC flags), and
// the rate step moved there too.
EcgSignal truthOf(const EcgSource& source, const std::string& spec, double& stepAtS) {
  EcgSignal truth;
  truth.source = spec;
  truth.rPeakTimesS = source.trueRTimesS();
  const auto* playback = dynamic_cast<const PlaybackEcgSource*>(&source);
  if (truth.rPeakTimesS.size() < 3 || !playback)
    throw std::invalid_argument("gate --clock real: " + spec +
                                " has no true R peaks to measure against (use synthetic:)");
  truth.rPeakIsPvc = playback->signal().rPeakIsPvc;
  if (stepAtS >= 0) stepAtS += truth.rPeakTimesS[0] - playback->signal().rPeakTimesS[0];
  return truth;
}

}  // namespace

nlohmann::json runRealClock(const RealClockRun& run) {
  CardiacScene scene(std::make_shared<const PhaseSeries>(
      loadSeries("phantom:size=64,phases=" + std::to_string(run.clock.phases))));
  scene.setCropToHeart(true);
  scene.setShading(true);
  auto window = vtkSmartPointer<vtkRenderWindow>::New();
  attachSharedXDisplay(window);
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);  // HWRC reads the opaque depth
  window->SetSize(run.size.width, run.size.height);
  window->AddRenderer(scene.renderer());
  const std::string unsupported = scene.fallBackIfUnsupported(window);
  if (!unsupported.empty()) throw std::runtime_error("gate --clock real: " + unsupported);

  const std::unique_ptr<EcgSource> source = openEcgSource(run.source);
  LiveGatingOptions options;
  options.clock = run.clock;
  options.detector = run.detector;
  LiveGating gating(*source, options);
  GatedDisplay display(scene, gating);
  display.calibrate(window);
  gating.start();

  std::vector<GateFrame> frames;
  double gatedAtS = -1, frameSum = 0;
  const double endS = EcgSource::nowS() + run.seconds;
  for (double now = EcgSource::nowS(); now < endS; now = EcgSource::nowS()) {
    GateFrame frame = display.begin(now);
    const bool gated = gating.gated();
    window->Render();
    window->WaitForCompletion();  // offscreen, the frame is there once drawn
    const double presentedS = EcgSource::nowS();
    display.end(frame, presentedS, presentedS);
    if (!gated) continue;
    if (gatedAtS < 0) gatedAtS = frame.startS;
    frameSum += frame.renderS;
    frames.push_back(frame);
  }
  const std::string failed = scene.fallBackOnFrameError();
  if (!failed.empty()) throw std::runtime_error("gate --clock real: " + failed);
  window->RemoveRenderer(scene.renderer());
  source->stop();

  double stepAtS = run.stepAtS;
  const EcgSignal truth = truthOf(*source, run.source, stepAtS);
  const SyncError e =
      SyncError::measure(frames, truth, run.clock, gatedAtS + kRealClockSettleS, stepAtS);
  if (e.frames == 0)
    std::cerr << "gate: " << run.source << ": no frame was scored in " << run.seconds
              << " s (the display gates after two R peaks; scoring starts " << kRealClockSettleS
              << " s later)\n";
  const StepCalibration& c = display.calibration();
  nlohmann::json j = {
      {"scenario", run.scenario},
      {"mode", run.clock.mode == GatingMode::Delayed ? "delayed" : "predictive"},
      {"clock", "real"},
      {"interpolated", run.clock.interpolation},
      {"detector", run.detector},
      {"render_mode", renderModeName(RenderMode::Mono)},
      {"source", run.source},
      {"seconds", run.seconds},
      {"size", std::to_string(run.size.width) + "x" + std::to_string(run.size.height)},
      {"frames_gated", frames.size()},
      {"frames_free", gating.framesFree()},
      {"mean_frame_ms", frames.empty() ? 0.0 : 1000 * frameSum / frames.size()},
      {"calibration_ms", {1000 * c.perFrameS, 1000 * c.perStepS}}};
  j.update(e.toJson());
  if (e.pvcDisturbedBeats >= 0) j["pvc_disturbed_beats"] = e.pvcDisturbedBeats;
  if (e.stepSettleBeats >= 0) j["step_settle_beats"] = e.stepSettleBeats;
  return j;
}

}  // namespace cardio
