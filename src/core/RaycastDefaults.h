#pragma once
// The default quality settings every raycaster (HWRC, SOFTRC) starts from, measured against the
// converged reference on the default phantom at 400x400 (docs/BENCHMARKS.md): early termination
// at 0.998 bounds the light a stopped ray loses to 0.002 * 255 = 0.5/255; at a quarter-voxel
// step the image is within 0.4/255 RMSE of the reference.
namespace cardio {

constexpr double kDefaultStepVoxels = 0.25;
constexpr double kDefaultEarlyTermination = 0.998;
// Bins of the pre-integration table over -1024..3071 HU (4 HU each), for HWRC and SOFTRC alike.
// Measured against the exact integrator (ExactRaycaster, docs/RENDERING.md): at 512 bins the
// reference was 0.18/255 RMSE from it on the default phantom (cardiac), at 1024 0.04/255.
constexpr int kPreIntegrationSize = 1024;

}  // namespace cardio
