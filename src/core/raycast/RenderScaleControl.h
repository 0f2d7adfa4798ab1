#pragma once
// The 3D view's interactive resolution while the cine plays free-running (no ECG gating): the
// render scale per axis, (0, 1], that holds a frame budget (the heart's phase interval). The
// 3D render's time is taken as proportional to its pixels, t3d(s) = c * s^2 (rays per pixel, the
// volume's fixed costs small beside them), and everything else in the frame (the MPR views,
// the panels, the swap) as a cost that does not depend on s. From each frame's two measured
// parts the full-resolution cost c is estimated (smoothed) and the scale follows as
// s = sqrt((budget - other) / c), clamped to [minimum, 1]. When paused or idle the view goes
// back to full resolution.
namespace cardio {

class RenderScaleControl {
 public:
  // The floor: below a quarter per axis the upscaled heart is too blurred to read.
  static constexpr double kDefaultMinimum = 0.25;
  // A new scale within this fraction of the present one is not taken: the reduced target is
  // not reallocated for noise.
  static constexpr double kDeadBand = 0.05;

  // Throws std::invalid_argument unless 0 < minimum <= 1.
  explicit RenderScaleControl(double minimum = kDefaultMinimum);

  // A playing frame took `renderS` seconds in the 3D view (at scale()) and `otherS` for the
  // rest; the next frame has `budgetS`. Returns the scale for the next frame. Throws
  // std::invalid_argument for a negative or non-finite time or a budget that is not positive.
  double update(double renderS, double otherS, double budgetS);
  // Paused or idle: full resolution (the estimate is kept for the next update).
  void idle() { scale_ = 1.0; }

  double scale() const { return scale_; }
  double minimum() const { return minimum_; }
  // The smoothed 3D render time at full resolution, s (0 before the first update).
  double fullResolutionS() const { return fullS_; }

 private:
  double minimum_;
  double scale_ = 1.0;
  double fullS_ = 0.0;
};

}  // namespace cardio
