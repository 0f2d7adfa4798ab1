#pragma once
// The default quality settings every raycaster (HWRC, SOFTRC) starts from, measured against the
// converged reference on the default phantom at 400x400 (docs/BENCHMARKS.md): early termination
// at 0.998 bounds the light a stopped ray loses to 0.002 * 255 = 0.5/255; at a quarter-voxel
// step the image is within 0.4/255 RMSE of the reference.
namespace cardio {

constexpr double kDefaultStepVoxels = 0.25;
constexpr double kDefaultEarlyTermination = 0.998;
// Bins of the pre-integration table over -1024..3071 HU. Measured against the exact integrator
// (ExactRaycaster, docs/RENDERING.md) on the default phantom (cardiac): the reference was
// 0.18/255 RMSE from it at 512 bins and 0.04/255 at 1024, so the reference uses 1024. HWRC and
// SOFTRC keep 512: 1024 cost HWRC 16-25 % of its frame rate on llvmpipe for 0.04/255 less error
// (0.456 -> 0.415/255 at the default step), which no display shows.
constexpr int kPreIntegrationSize = 512;
constexpr int kReferencePreIntegrationSize = 1024;

}  // namespace cardio
