#pragma once
// `bench --suite 4d`: the paper's Fig. 13 experiment (3.7). Static fps renders one phase over a
// camera orbit; dynamic fps shows a new phase every frame of the same orbit, so the difference
// is what changing the volume costs: nothing for HWRC's resident phase textures (dynamic texture
// binding), one upload per frame for its streaming ring (from pixel buffers filled ahead, or
// synchronously in the frame a phase enters the ring) and for VTK's input swap. Two more HWRC pairs
// measure the 4D options: temporal interpolation (a blend of two phase textures every frame) and
// the per-phase empty-space grid against the union grid, whose last frames must be the same image.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "bench/RaycastBenchmark.h"

namespace cardio {

struct CineSuiteConfig {
  std::vector<BenchmarkDataset> datasets;
  std::string preset = "cardiac";
  int width = 400, height = 400;
  int frames = 40;  // timed orbit frames, azimuth stepping 360/frames degrees
  int warmup = 3;   // untimed frames before them
  double step = 0.5;
  // The rows to run (names as in CineRecord::mapper); empty: all. hwrc-phase-grid needs hwrc.
  std::vector<std::string> rows;

  // phantom (default size) with 10 and 20 phases; `large` adds 512x512x256 with 10 and 20
  // phases (about 8 GB of memory and 15 minutes on llvmpipe).
  static CineSuiteConfig standard(bool large);
};

// One mapper in one mode over the orbit.
struct CineRecord {
  std::string dataset;
  // hwrc, hwrc-streaming, hwrc-streaming-sync, hwrc-interpolated, hwrc-phase-grid, vtk-swap,
  // vtk-visibility
  std::string mapper;
  // static (phase 0 every frame) or dynamic (phase frame % N); hwrc-interpolated shows cardiac
  // time (k + 1/2) / N, halfway between phases k and k + 1 (static: k = 0, dynamic: k = frame).
  std::string mode;
  int phases = 0;
  int width = 0, height = 0, frames = 0;
  double ms = 0;         // median wall time per frame
  double msUpload = 0;   // dynamic ms minus the same mapper's static ms (0 for static rows)
  int uploads = 0;       // during the timed frames: hwrc 3D texture uploads, vtk-swap input swaps
  int uploadsTotal = 0;  // hwrc: GetVolumeUploadCount() after the run; vtk: uploads
  std::size_t gpuBytes =
      0;  // hwrc: GetPhaseTextureBytes(); vtk: int16 bytes of the phases it holds
  // Estimated GPU bytes of mapper state besides the phase textures, per mapper as its source
  // allocates it, times the mappers the idiom keeps: hwrc one pre-integration table (512^2
  // RGBA32F), one classification table (4096 RGBA32F), one window-sized 32-bit depth texture and
  // one 8-bit skip grid; VTK 9.1's vtkOpenGLGPUVolumeRayCastMapper one window-sized 32-bit depth
  // texture and its colour and opacity tables (1024 float RGB + 1024 float) per mapper.
  std::size_t stateBytes = 0;
  std::string residency;        // hwrc: GetPhaseResidency()
  int prefetchedUploads = 0;    // hwrc: of uploadsTotal, those from pixel buffers filled ahead
  double emptyBlocks = 0;       // hwrc: mean fraction of blocks the skip grid marked empty
  double rmseVsUnionGrid = -1;  // hwrc-phase-grid: last frame against hwrc's (0..255), else -1
  // The last frame (8-bit, as displayed) against the converged reference of what it shows, RMSE
  // over the footprint (0..255), as the raycast suite measures.
  double rmseVsReference = 0;
  std::vector<unsigned char> lastFrame;  // RGB of the last timed frame (not printed)

  double fps() const { return ms > 0 ? 1000.0 / ms : 0.0; }
};

// Per data set: the three ratios of the issue (fps over fps), 0 when a row is missing.
struct CineSummary {
  std::string dataset;
  double dynamicVsStaticHwrc = 0;
  double hwrcVsVtkSwapDynamic = 0;
  double hwrcVsVtkVisibilityDynamic = 0;  // the informed VTK idiom: one mapper per phase
  // Per idiom (hwrc resident, vtk-swap, vtk-visibility): phase texture bytes and the estimated
  // bytes of mapper state (CineRecord::stateBytes).
  std::size_t gpuBytesHwrc = 0, gpuBytesVtkSwap = 0, gpuBytesVtkVisibility = 0;
  std::size_t stateBytesHwrc = 0, stateBytesVtkSwap = 0, stateBytesVtkVisibility = 0;
  double dynamicVsStaticStreaming = 0;
  double prefetchVsSyncStreamingDynamic = 0;  // hwrc-streaming / hwrc-streaming-sync, dynamic
  double interpolatedVsNearestDynamic = 0;    // hwrc-interpolated dynamic / hwrc dynamic
  double phaseGridVsUnionDynamic = 0;         // hwrc-phase-grid dynamic / hwrc dynamic
};

// Runs every mapper and mode on every data set; `onRecord` sees each record as it is measured.
// Throws std::invalid_argument for a bad size, frame count or preset, and what loadSeries throws
// for a bad input.
std::vector<CineRecord> runCineSuite(const CineSuiteConfig& config,
                                     const std::function<void(const CineRecord&)>& onRecord,
                                     const std::function<void(const std::string&)>& progress);

CineSummary summarizeCine(const std::vector<CineRecord>& records, const std::string& dataset);

}  // namespace cardio
