#pragma once
// The two eyes of a stereo pair as explicit 4x4 matrices (paper 3.5): parallel view axes, each
// eye's scene shifted sideways and its frustum made asymmetric, never toed in, so a point's image
// row is the same in both eyes (no vertical parallax). Built from the mono camera: its view
// matrix (world -> eye, the camera looking down -z as in OpenGL and vtkCamera), its near and far
// clipping distances and the display's aspect zeta = h / w.
//
// Two presets:
// - paper: the paper's own numbers. d = l_n + 2 (l_f - l_n) / 3, theta = 45 degrees,
//   x~ = d tan(theta/2), y~ = x~ zeta, c_x = x~ l_n / d, c_y = c_x zeta; the scene is translated by
//   +c_x for the left eye and -c_x for the right (glTranslated), gamma = 0.2 c_x and
//   glFrustum(-c_x + eps, c_x + eps, -c_y, c_y, l_n, l_f) with eps = +gamma (left), -gamma
//   (right). Its zero-parallax plane follows from those numbers: l_n c_x / gamma = 5 l_n.
// - physical: eye separation e and focal distance f (the zero-parallax plane: the screen), the
//   mono camera's vertical view angle. The eyes sit at -/+ e/2 and the near-plane window is
//   shifted by -/+ (e/2) l_n / f, so points at distance f have zero disparity, nearer points
//   negative (crossed) and farther points positive parallax.
#include <array>
#include <string>

namespace cardio {

enum class StereoEye { Left, Right };
enum class StereoPreset { Paper, Physical };

// "paper" or "physical"; throws std::invalid_argument naming the text.
StereoPreset parseStereoPreset(const std::string& name);
std::string stereoPresetName(StereoPreset preset);

// glFrustum's six values: the near-plane window in eye coordinates and the clip distances.
struct Frustum {
  double left = 0, right = 0, bottom = 0, top = 0, nearDistance = 0, farDistance = 0;
};

struct MonoCamera {
  std::array<double, 16> view{};  // world -> eye, row-major (vtkCamera::GetViewTransformMatrix)
  double nearDistance = 0, farDistance = 0;  // the clipping range, > 0
  double viewAngleDeg = 30.0;                // vertical, as vtkCamera's (physical preset only)
  double zeta = 1.0;                         // display height / width
};

struct PhysicalStereo {
  double eyeSeparationMm = 65.0;
  double focalMm = 0.0;  // distance to the zero-parallax plane; <= 0: the mono focal distance
};

class StereoRig {
 public:
  using Matrix4 = std::array<double, 16>;  // row-major

  // Throws std::invalid_argument for a bad clipping range, aspect, view angle, or physical values
  // (non-positive separation, focal distance <= 0 after the default is applied).
  // `monoFocalMm` is the mono camera's distance to its focal point (the physical preset's default
  // focal distance).
  static StereoRig paper(const MonoCamera& mono);
  static StereoRig physical(const MonoCamera& mono, const PhysicalStereo& stereo,
                            double monoFocalMm);

  StereoPreset preset() const { return preset_; }
  // Sideways translation of the scene in eye coordinates for `eye` (paper: +c_x left, -c_x right).
  double sceneShift(StereoEye eye) const;
  Frustum frustum(StereoEye eye) const;
  // glFrustum's matrix for frustum(eye), row-major.
  Matrix4 projection(StereoEye eye) const;
  // Translate(sceneShift(eye), 0, 0) * mono view, row-major.
  Matrix4 view(StereoEye eye) const;
  // Distance from the eyes to the plane of zero disparity.
  double zeroParallaxDistance() const;
  // Horizontal NDC disparity x_right - x_left of a point at eye-space distance `distance` (> 0):
  // negative in front of the zero-parallax plane, positive behind it.
  double disparityNdc(double distance) const;

  // The paper's intermediate values (zero for the physical preset, except cx/cy: its near-plane
  // half-width and half-height).
  double focalDistance() const { return d_; }
  double xTilde() const { return xTilde_; }
  double yTilde() const { return yTilde_; }
  double cx() const { return cx_; }
  double cy() const { return cy_; }
  double gamma() const { return gamma_; }

  static Matrix4 frustumMatrix(const Frustum& f);

 private:
  StereoRig(StereoPreset preset, const MonoCamera& mono);

  StereoPreset preset_;
  MonoCamera mono_;
  double d_ = 0, xTilde_ = 0, yTilde_ = 0, cx_ = 0, cy_ = 0, gamma_ = 0;
  double halfWidth_ = 0;    // near-plane half-width of each eye's window
  double eyeOffset_ = 0;    // |sceneShift|
  double windowShift_ = 0;  // |eps| at the near plane
};

}  // namespace cardio
