#pragma once
// Dynamic multiresolution (paper 3.4, Fig. 2-3): a volume of interest (VOI), an axis-aligned box
// V_x ∩ V_y ∩ V_z in world mm, is sampled at the small step ŝ and the context around it at the
// large step s̃ = n·ŝ. The rule, per sample point p of RENDERING.md's schedule (point i at
// tEnter + (i − 1 + j)·ŝ): the next point is p's successor when p or the point n ahead of p
// (p + s̃, cut at the ray's exit) lies in the VOI, else the point n ahead. Both steps stay on
// the small-step grid, so inside the VOI the samples are exactly the uniform image's.
//
// The context's colour is kept uniform with the VOI by one of three adjustments of the large
// segment's opacity α = 1 − exp(−τ̄·f·L) (L its length; colour premultiplied by the same α):
//   exact  f = 1: pre-integration already corrects opacity exactly for the step taken;
//   none   f = 1/n: the segment counted as one small step, the paper's Fig. 12(a);
//   lambda f = λ/n: the paper's scaling factor λ (eq. 9) applied to that uncorrected segment's
//          optical depth; λ = 1 is `none`, λ = n is `exact`.
// SOFTRC (render/SoftwareRaycaster) uses this class; HWRC's shaders/multiresolution.glsl is the
// same rule in GLSL.
#include <string>
#include <utility>

#include "core/raycast/RayCamera.h"
#include "core/VolumeGeometry.h"

namespace cardio {

enum class MultiresAdjust { Exact, Lambda, None };

// "exact" | "lambda" | "none"; throws std::invalid_argument naming the bad value.
MultiresAdjust parseMultiresAdjust(const std::string& name);
std::string multiresAdjustName(MultiresAdjust adjust);

class VoiStepPolicy {
 public:
  // The paper's λ: initial 1.0, adjusted in steps of 0.1, typically 1.5-2.5; 1.9 at n = 3.
  static constexpr double kPaperLambda = 1.9;
  static constexpr double kLambdaIncrement = 0.1;

  // Throws std::invalid_argument for a box with a non-finite corner or low > high, n < 2, or
  // a λ that is not a positive number.
  VoiStepPolicy(const Vec3& low, const Vec3& high, int n, MultiresAdjust adjust,
                double lambda = kPaperLambda);

  // The box centred on the volume's world bounding box (its voxel centres) holding `fraction`
  // of its volume: every side scaled by fraction^(1/3). Throws for a fraction outside (0, 1].
  static std::pair<Vec3, Vec3> centredBox(const VolumeGeometry& geometry, double fraction);
  // "x0,y0,z0,x1,y1,z1" (world mm, any two opposite corners) or one number in (0, 1], the
  // centredBox of that fraction. Throws std::invalid_argument quoting `text`.
  static std::pair<Vec3, Vec3> parseVoi(const std::string& text, const VolumeGeometry& geometry);

  const Vec3& low() const { return low_; }
  const Vec3& high() const { return high_; }
  int n() const { return n_; }
  MultiresAdjust adjust() const { return adjust_; }
  double lambda() const { return lambda_; }

  // Where the ray origin + t·direction (world) is in V_x ∩ V_y ∩ V_z: p(t) is in the VOI exactly
  // when t ∈ [enter, exit] (the box is convex), so a ray is tested once, not every point. An
  // empty interval (enter > exit) when the ray misses the box or only touches it.
  RayInterval span(const Vec3& origin, const Vec3& direction) const;
  static bool inside(const RayInterval& span, double t) {
    return t >= span.enter && t <= span.exit;
  }
  // How many schedule points the step from a point advances: 1 (the small step) when the point
  // or the point n ahead is in the VOI, else n.
  int advance(bool pointInVoi, bool pointAheadInVoi) const {
    return pointInVoi || pointAheadInVoi ? 1 : n_;
  }
  // f of a segment that advanced `points` points (see above): 1 for a small step.
  double lengthFactor(int points) const { return points == 1 ? 1.0 : largeFactor_; }
  // One line, e.g. "VOI (-10,-10,-10)-(10,10,10) mm, n = 3, lambda 1.9".
  std::string describe() const;

 private:
  Vec3 low_, high_;
  int n_;
  MultiresAdjust adjust_;
  double lambda_;
  double largeFactor_;
};

}  // namespace cardio
