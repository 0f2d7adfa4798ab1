#pragma once
// The default quality settings every raycaster (HWRC, SOFTRC) starts from, measured against the
// converged reference on the default phantom at 400x400 (docs/BENCHMARKS.md): early termination
// at 0.998 bounds the light a stopped ray loses to 0.002 * 255 = 0.5/255; at a quarter-voxel
// step the image is within 0.4/255 RMSE of the reference.
namespace cardio {

constexpr double kDefaultStepVoxels = 0.25;
constexpr double kDefaultEarlyTermination = 0.998;

}  // namespace cardio
