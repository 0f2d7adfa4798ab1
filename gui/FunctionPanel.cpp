#include "FunctionPanel.h"

#include <vtkActor.h>
#include <vtkPolyData.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "MprView.h"
#include "core/analysis/ChamberSeedFinder.h"
#include "core/analysis/PeriodicFit.h"

namespace cardio {

namespace {

const char* const kChambers[] = {"lv", "rv"};

std::string planeKey(const ReslicePlane& p, std::size_t phase) {
  std::ostringstream s;
  s << std::setprecision(9) << phase;
  for (const Vec3* v : {&p.centre(), &p.right(), &p.up()})
    s << ' ' << (*v)[0] << ' ' << (*v)[1] << ' ' << (*v)[2];
  s << ' ' << p.spacingX() << ' ' << p.spacingY() << ' ' << p.width() << ' ' << p.height();
  return s.str();
}

}  // namespace

FunctionPanel::FunctionPanel(const PhaseSeries& series, vtkRenderer* renderer)
    : series_(series), renderer_(renderer) {
  renderer_->AddActor(surface_.actor());
}

FunctionPanel::~FunctionPanel() {
  progress_.cancel = true;
  if (worker_.joinable()) worker_.join();
  renderer_->RemoveActor(surface_.actor());
}

void FunctionPanel::setHome(float left, float top, bool collapsed) {
  home_[0] = left;
  home_[1] = top;
  startCollapsed_ = collapsed;
}

void FunctionPanel::start(const std::string& chamber, const std::optional<Vec3>& seed) {
  if (running()) return;
  chamber_ = chamber == "rv" ? 1 : 0;
  progress_.phasesDone = 0;
  progress_.cancel = false;
  surfacesBuilt_ = 0;
  status_.clear();
  BloodPoolOptions options;  // copied: the worker never reads the panel's controls
  options.papillaryInPool = papillaryIn_;
  options.keepMask = true;
  worker_ = std::thread(&FunctionPanel::run, this, chamber, seed, options);
}

// The worker: nothing here touches ImGui, GL or the panel's display state.
void FunctionPanel::run(std::string chamber, std::optional<Vec3> seed, BloodPoolOptions options) {
  const auto begin = std::chrono::steady_clock::now();
  Outcome out;
  out.chamber = chamber;
  out.automatic = !seed;
  try {
    if (!seed) seed = ChamberSeedFinder(series_.phase(0).volume).seed(chamber);
    if (!seed) throw std::invalid_argument("no " + chamber + " chamber found: give a seed");
    out.function = VentricularFunction::measure(series_, *seed, options, &progress_);
    for (const BloodPoolMask& mask : out.function.masks) {
      if (progress_.cancel) throw FunctionCancelled("cancelled");
      out.surfaces.push_back(ChamberSurface::build(mask, series_.geometry()));
      ++surfacesBuilt_;
    }
  } catch (const FunctionCancelled&) {
    out.error = "cancelled";
  } catch (const std::exception& e) {
    out.error = e.what();
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  std::lock_guard<std::mutex> lock(mutex_);
  finished_ = std::move(out);
}

void FunctionPanel::update(std::size_t shownPhase) {
  shownPhase_ = shownPhase;
  finish();
  surface_.showPhase(shownPhase);
}

void FunctionPanel::finish() {
  std::optional<Outcome> done;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    done.swap(finished_);
  }
  if (!done) return;
  worker_.join();
  report(*done);
  if (!done->error.empty()) {
    status_ = done->error;
    return;
  }
  std::ostringstream s;
  s << std::fixed << std::setprecision(1) << "done in " << done->seconds << " s";
  status_ = s.str();
  surface_.setSurfaces(done->surfaces);
  surface_.setColor(done->chamber == "rv" ? 0.3 : 0.95, done->chamber == "rv" ? 0.55 : 0.35,
                    done->chamber == "rv" ? 0.95 : 0.3);
  surface_.setOpacity(surfaceOpacity_);
  surface_.setVisible(showSurface_);
  surface_.showPhase(shownPhase_);
  const Vec3& seed = done->function.seedMm;
  for (int a = 0; a < 3; ++a) seed_[a] = static_cast<float>(seed[a]);
  outlines_.clear();
  result_ = std::move(done);
}

void FunctionPanel::report(const Outcome& o) const {
  if (!o.error.empty()) {
    std::cout << "function: " << o.chamber << " failed: " << o.error << std::endl;
    return;
  }
  const ChamberFunction& f = o.function;
  std::cout << std::setprecision(12) << "function: " << o.chamber
            << " phases=" << f.volumesMl.size() << " edv_ml=" << f.edvMl << " esv_ml=" << f.esvMl
            << " sv_ml=" << f.svMl << " ef=" << f.ef << " ef_fit=" << f.efFit
            << " threshold_hu=" << f.thresholdHu << " seed_mm=" << f.seedMm[0] << "," << f.seedMm[1]
            << "," << f.seedMm[2] << " seed=" << (o.automatic ? "automatic" : "given")
            << " surfaces=" << o.surfaces.size() << std::endl;
}

bool FunctionPanel::mouseDown(MprView& view, ImVec2 screen, int button, int) {
  if (!picking_ || button != ImGuiMouseButton_Left) return false;
  const Vec3 w = view.screenToWorld(screen);
  for (int a = 0; a < 3; ++a) seed_[a] = static_cast<float>(w[a]);
  picking_ = false;
  seedMode_ = 1;
  start(kChambers[chamber_], w);
  return true;
}

void FunctionPanel::draw(const MprView& view, ImDrawList* drawList) const {
  if (picking_ && view.contains(ImGui::GetIO().MousePos))
    drawList->AddCircle(ImGui::GetIO().MousePos, 8, IM_COL32(255, 220, 0, 255), 16, 1.5f);
  if (!showOutline_ || !result_ || result_->function.masks.empty()) return;
  const std::size_t phase = std::min(view.shownPhase(), result_->function.masks.size() - 1);
  CachedOutline& cache = outlines_[view.name()];
  const std::string key = planeKey(view.plane(), phase);
  if (cache.key != key) {
    cache.key = key;
    cache.segments =
        ChamberOutline::onPlane(result_->function.masks[phase], series_.geometry(), view.plane());
  }
  const ImU32 colour =
      result_->chamber == "rv" ? IM_COL32(90, 150, 255, 255) : IM_COL32(255, 90, 70, 255);
  drawList->PushClipRect(view.rectMin(), view.rectMax(), true);
  for (const OutlineSegment& s : cache.segments)
    drawList->AddLine(view.worldToScreen(s.a), view.worldToScreen(s.b), colour, 1.5f);
  drawList->PopClipRect();
}

void FunctionPanel::drawSeed() {
  ImGui::RadioButton("automatic", &seedMode_, 0);
  ImGui::SameLine();
  ImGui::RadioButton("seed (mm)", &seedMode_, 1);
  if (seedMode_ == 1) ImGui::InputFloat3("seed LPS mm", seed_, "%.1f");
  if (ImGui::Button(picking_ ? "click in an MPR view..." : "pick in MPR")) picking_ = !picking_;
  ImGui::SameLine();
  ImGui::Checkbox("papillary in pool", &papillaryIn_);
}

void FunctionPanel::drawProgress() {
  const std::size_t n = series_.size();
  const float done =
      static_cast<float>(progress_.phasesDone.load() + surfacesBuilt_.load()) / (2.0f * n);
  char text[64];
  std::snprintf(text, sizeof text, "%zu / %zu phases, %zu surfaces", progress_.phasesDone.load(), n,
                surfacesBuilt_.load());
  ImGui::ProgressBar(done, ImVec2(220, 0), text);
  ImGui::SameLine();
  if (ImGui::Button("cancel")) progress_.cancel = true;
}

void FunctionPanel::drawCurve(double cardiacFraction) {
  const ChamberFunction& f = result_->function;
  const ImVec2 size(300, 110);
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  ImGui::InvisibleButton("##curve", size);
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(p0, ImVec2(p0.x + size.x, p0.y + size.y), IM_COL32(20, 22, 30, 255));
  const double lo = 0.9 * f.esvMl, hi = 1.05 * f.edvMl;
  auto at = [&](double t, double ml) {
    return ImVec2(p0.x + static_cast<float>(t) * size.x,
                  p0.y + size.y - static_cast<float>((ml - lo) / (hi - lo)) * size.y);
  };
  if (f.volumesMl.size() >= 3) {
    std::vector<double> t;
    for (double p : f.phasePercent) t.push_back(p / 100);
    const PeriodicFit fit(t, f.volumesMl);
    std::vector<ImVec2> curve;
    for (int i = 0; i <= 100; ++i) curve.push_back(at(i / 100.0, fit(i / 100.0)));
    dl->AddPolyline(curve.data(), static_cast<int>(curve.size()), IM_COL32(120, 160, 220, 200), 0,
                    1.5f);
  }
  for (std::size_t k = 0; k < f.volumesMl.size(); ++k) {
    const ImVec2 p = at(f.phasePercent[k] / 100, f.volumesMl[k]);
    const bool marked = k == f.phaseEd || k == f.phaseEs;
    dl->AddCircleFilled(p, marked ? 4.5f : 3.0f,
                        marked ? IM_COL32(255, 200, 60, 255) : IM_COL32(230, 230, 230, 255));
    if (marked)
      dl->AddText(ImVec2(p.x + 5, p.y - 14), IM_COL32(255, 200, 60, 255),
                  k == f.phaseEd ? "ED" : "ES");
  }
  const float x = p0.x + static_cast<float>(cardiacFraction) * size.x;
  dl->AddLine(ImVec2(x, p0.y), ImVec2(x, p0.y + size.y), IM_COL32(255, 80, 80, 255), 1.5f);
  ImGui::TextDisabled("volume over R-R (%.0f..%.0f ml), red: now", lo, hi);
}

void FunctionPanel::drawResult(double cardiacFraction) {
  const ChamberFunction& f = result_->function;
  ImGui::Text("%s: %zu phases", result_->chamber == "rv" ? "RV" : "LV", f.volumesMl.size());
  drawCurve(cardiacFraction);
  ImGui::Text("EDV %6.1f ml (phase %zu)  ESV %6.1f ml (phase %zu)", f.edvMl, f.phaseEd + 1, f.esvMl,
              f.phaseEs + 1);
  ImGui::Text("SV  %6.1f ml  EF %5.1f %%", f.svMl, 100 * f.ef);
  if (f.fitHarmonics > 0) {
    std::vector<double> t;
    for (double p : f.phasePercent) t.push_back(p / 100);
    const PeriodicFit fit(t, f.volumesMl);
    ImGui::Text("fit (%d harmonics): EDV %.1f  ESV %.1f  SV %.1f ml  EF %.1f %%", f.fitHarmonics,
                fit.maximum(), fit.minimum(), fit.maximum() - fit.minimum(), 100 * f.efFit);
  }
  ImGui::Text("threshold %.0f HU (blood %.0f, myocardium %.0f)", f.thresholdHu, f.bloodHu,
              f.myocardiumHu);
  ImGui::Text("seed (%.1f, %.1f, %.1f) mm", f.seedMm[0], f.seedMm[1], f.seedMm[2]);
  if (shownPhase_ < f.volumesMl.size())
    ImGui::Text("phase %zu shown: %.1f ml", shownPhase_ + 1, f.volumesMl[shownPhase_]);
  if (ImGui::Checkbox("surface", &showSurface_)) surface_.setVisible(showSurface_);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(120);
  if (ImGui::SliderFloat("opacity##surface", &surfaceOpacity_, 0.05f, 1.0f, "%.2f"))
    surface_.setOpacity(surfaceOpacity_);
  ImGui::SameLine();
  ImGui::Checkbox("outline", &showOutline_);
}

void FunctionPanel::draw(double cardiacFraction) {
  ImGui::SetNextWindowPos(ImVec2(home_[0], home_[1]), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowCollapsed(startCollapsed_, ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("function", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::End();  // collapsed
    return;
  }
  ImGui::SetNextItemWidth(80);
  ImGui::Combo("chamber", &chamber_, "LV\0RV\0");
  drawSeed();
  if (running()) {
    drawProgress();
  } else if (ImGui::Button("measure")) {
    std::optional<Vec3> seed;
    if (seedMode_ == 1) seed = Vec3{seed_[0], seed_[1], seed_[2]};
    start(kChambers[chamber_], seed);
  }
  if (!status_.empty()) {
    ImGui::SameLine();
    if (result_ && status_.rfind("done", 0) == 0)
      ImGui::TextDisabled("%s", status_.c_str());
    else
      ImGui::TextColored(ImVec4(1.0f, 0.6f, 0.3f, 1.0f), "%s", status_.c_str());
  }
  if (result_) drawResult(cardiacFraction);
  ImGui::End();
}

}  // namespace cardio
