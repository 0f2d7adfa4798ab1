#include "core/raycast/StereoRig.h"

#include <cmath>
#include <stdexcept>

namespace cardio {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kPaperApertureDeg = 45.0;  // theta, paper 3.5
constexpr double kPaperGammaFactor = 0.2;   // gamma = 0.2 c_x, paper 3.5

double sign(StereoEye eye) { return eye == StereoEye::Left ? 1.0 : -1.0; }
}  // namespace

StereoPreset parseStereoPreset(const std::string& name) {
  if (name == "paper") return StereoPreset::Paper;
  if (name == "physical") return StereoPreset::Physical;
  throw std::invalid_argument("unknown stereo preset '" + name + "' (known: paper, physical)");
}

std::string stereoPresetName(StereoPreset preset) {
  return preset == StereoPreset::Paper ? "paper" : "physical";
}

StereoRig::StereoRig(StereoPreset preset, const MonoCamera& mono) : preset_(preset), mono_(mono) {
  if (!(mono.nearDistance > 0) || !(mono.farDistance > mono.nearDistance) ||
      !std::isfinite(mono.farDistance))
    throw std::invalid_argument("stereo: clipping range must satisfy 0 < near < far");
  if (!(mono.zeta > 0) || !std::isfinite(mono.zeta))
    throw std::invalid_argument("stereo: the display aspect h/w must be positive");
  for (double v : mono.view)
    if (!std::isfinite(v)) throw std::invalid_argument("stereo: view matrix is not finite");
}

StereoRig StereoRig::paper(const MonoCamera& mono) {
  StereoRig rig(StereoPreset::Paper, mono);
  const double ln = mono.nearDistance, lf = mono.farDistance;
  const double theta = kPaperApertureDeg * kPi / 180.0;
  rig.d_ = ln + 2.0 * (lf - ln) / 3.0;
  rig.xTilde_ = rig.d_ * std::tan(theta / 2.0);
  rig.yTilde_ = rig.xTilde_ * mono.zeta;
  rig.cx_ = rig.xTilde_ * ln / rig.d_;
  rig.cy_ = rig.cx_ * mono.zeta;
  rig.gamma_ = kPaperGammaFactor * rig.cx_;
  rig.halfWidth_ = rig.cx_;
  rig.eyeOffset_ = rig.cx_;  // c_x = c / 2: the scene is translated by c_x
  rig.windowShift_ = rig.gamma_;
  return rig;
}

StereoRig StereoRig::physical(const MonoCamera& mono, const PhysicalStereo& stereo,
                              double monoFocalMm) {
  StereoRig rig(StereoPreset::Physical, mono);
  if (!(mono.viewAngleDeg > 0 && mono.viewAngleDeg < 180))
    throw std::invalid_argument("stereo: view angle must lie in (0, 180) degrees");
  if (!(stereo.eyeSeparationMm > 0) || !std::isfinite(stereo.eyeSeparationMm))
    throw std::invalid_argument("stereo: eye separation must be a positive number of mm");
  const double focal = stereo.focalMm > 0 ? stereo.focalMm : monoFocalMm;
  if (!(focal > 0) || !std::isfinite(focal))
    throw std::invalid_argument("stereo: focal distance must be a positive number of mm");
  const double ln = mono.nearDistance;
  rig.d_ = focal;
  rig.cy_ = ln * std::tan(0.5 * mono.viewAngleDeg * kPi / 180.0);
  rig.cx_ = rig.cy_ / mono.zeta;
  rig.halfWidth_ = rig.cx_;
  rig.eyeOffset_ = 0.5 * stereo.eyeSeparationMm;
  // Similar triangles: the window shift at the near plane that puts the two frusta's centre lines
  // through the same point at distance `focal`.
  rig.windowShift_ = rig.eyeOffset_ * ln / focal;
  return rig;
}

double StereoRig::sceneShift(StereoEye eye) const { return sign(eye) * eyeOffset_; }

Frustum StereoRig::frustum(StereoEye eye) const {
  const double eps = sign(eye) * windowShift_;
  return {-halfWidth_ + eps, halfWidth_ + eps, -cy_, cy_, mono_.nearDistance, mono_.farDistance};
}

StereoRig::Matrix4 StereoRig::frustumMatrix(const Frustum& f) {
  const double n = f.nearDistance, fa = f.farDistance;
  Matrix4 m{};
  m[0] = 2 * n / (f.right - f.left);
  m[2] = (f.right + f.left) / (f.right - f.left);
  m[5] = 2 * n / (f.top - f.bottom);
  m[6] = (f.top + f.bottom) / (f.top - f.bottom);
  m[10] = -(fa + n) / (fa - n);
  m[11] = -2 * fa * n / (fa - n);
  m[14] = -1;
  return m;
}

StereoRig::Matrix4 StereoRig::projection(StereoEye eye) const {
  return frustumMatrix(frustum(eye));
}

StereoRig::Matrix4 StereoRig::view(StereoEye eye) const {
  // Translate(s, 0, 0) * V changes only the first row's translation.
  Matrix4 v = mono_.view;
  const double s = sceneShift(eye);
  for (int c = 0; c < 4; ++c) v[c] += s * v[12 + c];
  return v;
}

double StereoRig::zeroParallaxDistance() const {
  return eyeOffset_ * mono_.nearDistance / windowShift_;
}

double StereoRig::disparityNdc(double distance) const {
  if (!(distance > 0)) throw std::invalid_argument("stereo: disparity needs a positive distance");
  return 2.0 * (windowShift_ - mono_.nearDistance * eyeOffset_ / distance) / halfWidth_;
}

}  // namespace cardio
