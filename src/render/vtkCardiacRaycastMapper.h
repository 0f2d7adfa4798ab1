#pragma once
// HWRC: cardio4d's GPU raycaster (paper 3.3), a vtkVolumeMapper that draws in an ordinary
// vtkRenderer next to other props. One full-screen quad runs shaders/raycast.frag, which follows
// docs/RENDERING.md exactly: pixel rays from the inverse composite projection, clipped to the
// volume box in index space, the near plane, up to 16 clipping planes and the opaque depth, then
// cut into the pieces VTK's cropping region flags keep (planes in data coordinates); trilinear
// int16 samples; pre-integrated (front, back) segments composited front to back (eq. 7-8) with
// early ray termination; jittered start; empty-space leaps; MIP / MinIP.
//
// Input: a vtkImageData of one VTK_SHORT component (HU) with origin, spacing and direction
// matrix (SetInputData / SetInputConnection). Colour and opacity come from the
// cardio::TransferFunction given to SetTransferFunction; the vtkVolumeProperty's transfer
// functions, shading and interpolation settings are ignored.
//
// 4D (paper 3.7, dynamic texture binding): SetPhaseSeries puts every phase on the GPU once as
// its own texture (cardio::PhaseTextureSet) and then takes precedence over the input. Each frame
// binds the phase SetPhase names, or the two phases bracketing SetCardiacTime's R-R fraction,
// blending their HU with the bracket's weight (hu = mix(hu_k, hu_k+1, w)) unless temporal
// interpolation is off (then phase k is shown). Program, tables and the empty-space flags (the
// union of the phases' block ranges) are shared by all phases.
#include <vtkVolumeMapper.h>

#include <cstddef>
#include <memory>
#include <optional>
#include <string>

#include "core/raycast/RaycastDefaults.h"
#include "core/raycast/VoiStepPolicy.h"
#include "render/vtkCardiacVolumeMapper.h"

class vtkOpenGLRenderWindow;
class vtkRenderWindow;
class vtkTextureObject;

namespace cardio {
class PhaseSeries;
class PhaseTextureSet;
class RaycastDepthTexture;
class RaycastEmptySpace;
class UpscaledTarget;
class RaycastProgram;
class RaycastTransferTables;
class RaycastVolumeTexture;
}  // namespace cardio

class vtkCardiacRaycastMapper : public vtkCardiacVolumeMapper {
 public:
  static vtkCardiacRaycastMapper* New();
  vtkTypeMacro(vtkCardiacRaycastMapper, vtkCardiacVolumeMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  // Step in voxels of the smallest spacing (RENDERING.md: stepMm = step * min(spacing)).
  vtkSetClampMacro(SampleStep, double, 1e-6, 1e3);
  vtkGetMacro(SampleStep, double);
  // A ray stops once its accumulated opacity reaches this (1 never stops early).
  vtkSetClampMacro(EarlyRayTermination, double, 1e-6, 1.0);
  vtkGetMacro(EarlyRayTermination, double);
  vtkSetMacro(Jitter, bool);
  vtkGetMacro(Jitter, bool);
  vtkBooleanMacro(Jitter, bool);
  vtkSetMacro(EmptySpaceSkipping, bool);
  vtkGetMacro(EmptySpaceSkipping, bool);
  vtkBooleanMacro(EmptySpaceSkipping, bool);
  // Phong shading from on-the-fly central differences (off by default; outside RENDERING.md).
  // Its ambient, diffuse, specular and specular power are the vtkVolumeProperty's.
  vtkSetMacro(Shading, bool);
  vtkGetMacro(Shading, bool);
  // Render resolution per axis, (0, 1]: below 1 the rays are cast into a target that much
  // smaller and drawn upscaled (cardio::UpscaledTarget; the ECG gating's resolution control).
  vtkSetClampMacro(RenderScale, double, 0.05, 1.0);
  vtkGetMacro(RenderScale, double);
  vtkBooleanMacro(Shading, bool);
  // BlendMode: vtkVolumeMapper's COMPOSITE_BLEND, MAXIMUM_INTENSITY_BLEND or
  // MINIMUM_INTENSITY_BLEND; other modes are refused with an error at render time.

  // Dynamic multiresolution (paper 3.4, shaders/multiresolution.glsl, core/raycast/VoiStepPolicy):
  // the VOI at the small step, the context at n small steps with the policy's adjustment; none (the
  // default) samples every small step. Composite blending only. The VOI, n and the adjustment
  // are uniforms: changing them compiles and uploads nothing (turning it on or off selects the
  // MULTIRES variant, compiled once).
  void SetMultiresolution(const std::optional<cardio::VoiStepPolicy>& policy);
  const std::optional<cardio::VoiStepPolicy>& GetMultiresolution() const {
    return this->Multiresolution;
  }
  // GLSL programs compiled so far (one per variant used).
  int GetProgramCompileCount() const;

  // The fragment shader drawn (default "raycast.frag"); benchmarks use "fetch_only.frag" to
  // measure the bare trilinear sampling rate. Throws std::runtime_error for an unknown name.
  void SetFragmentShader(const std::string& name);

  // Whether `window`'s GL (3.3 or newer) builds HWRC's program; false means use SOFTRC. It makes
  // the window's context current (initialising the window if needed).
  static bool IsSupported(vtkRenderWindow* window);

  // The 4D series drawn instead of the input (copied); shows phase 0 until SetCardiacTime or
  // SetPhase. The input becomes an image of the series' geometry without voxels (a vtkVolume
  // draws only mappers that have an input). Throws std::invalid_argument for an empty series.
  void SetPhaseSeries(const cardio::PhaseSeries& series);
  // The same without a copy: the mapper shares the series (whose voxels stay untouched).
  void SetPhaseSeries(std::shared_ptr<const cardio::PhaseSeries> series);
  // Frees the phase textures and clears that placeholder input: give an input again to draw one.
  void RemovePhaseSeries();
  bool HasPhaseSeries() const { return static_cast<bool>(this->PhaseTextures); }
  // Cardiac time as a fraction of R-R (wrapped into [0, 1)); picks the bracketing phases k, k+1
  // and weight w with PhaseSeries::bracket. Throws std::logic_error without a series.
  void SetCardiacTime(double fraction);
  // Exactly phase k. Throws std::out_of_range naming the count when there is no such phase.
  void SetPhase(int k);
  // The empty-space grid of a series: per frame (its phase, or the union of the two it blends;
  // on) or the union over all phases (off, the default). Both give the same image; which is
  // faster is measured by `bench --suite 4d` (docs/BENCHMARKS.md).
  void SetPerPhaseSkipGrid(bool perPhase);
  bool GetPerPhaseSkipGrid() const { return this->PerPhaseSkipGrid; }
  // Fraction of the blocks the last frame's series grid marked empty (0 without a series).
  double GetEmptyBlockFraction() const;
  // Blend the two bracketing phases (default) or show the first one only.
  vtkSetMacro(TemporalInterpolation, bool);
  vtkGetMacro(TemporalInterpolation, bool);
  vtkBooleanMacro(TemporalInterpolation, bool);
  // The phases a frame now binds and the weight of the second (0: one texture is sampled).
  int GetFirstPhase() const { return static_cast<int>(this->FirstPhase); }
  int GetSecondPhase() const { return static_cast<int>(this->SecondPhase); }
  double GetPhaseWeight() const;
  // GPU memory the phase textures hold (2 bytes per voxel per resident phase), 0 without one.
  std::size_t GetPhaseTextureBytes() const;
  // Bytes the phase textures may take; 0 (default) uses the free GPU memory where the GL reports
  // it (GL_NVX_gpu_memory_info, GL_ATI_meminfo), else keeps every phase resident. Over budget a
  // ring of resident phases is filled ahead of the phase shown (cardio::PhaseTextureSet).
  void SetPhaseMemoryBudget(std::size_t bytes);
  std::size_t GetPhaseMemoryBudget() const { return this->PhaseMemoryBudget; }
  // How a streaming ring is filled (cardio::PhaseTextureSet::Prefetch): ahead through pixel
  // buffers (ALWAYS), each phase uploaded in the frame that brings it into the ring (NEVER), or
  // AUTO (default): pixel buffers unless the GL is a CPU rasteriser such as llvmpipe.
  enum StreamingPrefetchMode { PREFETCH_AUTO = 0, PREFETCH_ALWAYS = 1, PREFETCH_NEVER = 2 };
  void SetStreamingPrefetch(int mode);
  int GetStreamingPrefetch() const { return this->StreamingPrefetch; }
  void SetStreamingPrefetchToAuto() { this->SetStreamingPrefetch(PREFETCH_AUTO); }
  void SetStreamingPrefetchToAlways() { this->SetStreamingPrefetch(PREFETCH_ALWAYS); }
  void SetStreamingPrefetchToNever() { this->SetStreamingPrefetch(PREFETCH_NEVER); }
  // Which mode the series is in, e.g. "all 10 phases resident (budget: no GPU memory query)" or
  // "streaming ring of 3 of 10 phases filled ahead through 2 pixel buffers (budget: configured)".
  std::string GetPhaseResidency() const;

  // 3D texture uploads so far: one per input change and one per phase of a series, none for
  // camera, TF or phase changes (a streaming ring adds one per phase entering it).
  int GetVolumeUploadCount() const;
  // Of a streaming ring's uploads, those from pixel buffers filled ahead of time, and those a
  // frame made itself for the phases it was about to show (cold start, jump); 0 without a series.
  int GetPrefetchedUploadCount() const;
  int GetSynchronousUploadCount() const;
  // Pre-integration table builds so far: one per transfer-function change.
  int GetTableBuildCount() const;

  void ReleaseGraphicsResources(vtkWindow* window) override;
  // A phase series' box when one is set, else the input's (vtkCardiacVolumeMapper).
  double* GetBounds() override;
  void GetBounds(double bounds[6]) override { vtkVolumeMapper::GetBounds(bounds); }

 protected:
  vtkCardiacRaycastMapper();
  ~vtkCardiacRaycastMapper() override;

  double SampleStep = cardio::kDefaultStepVoxels;
  double EarlyRayTermination = cardio::kDefaultEarlyTermination;
  bool Jitter = true;
  bool EmptySpaceSkipping = true;
  bool Shading = false;
  bool TemporalInterpolation = true;
  double RenderScale = 1.0;

 private:
  vtkCardiacRaycastMapper(const vtkCardiacRaycastMapper&) = delete;
  void operator=(const vtkCardiacRaycastMapper&) = delete;

  // The raycast.frag variant: BLEND_MODE 0/1/2 (composite, MIP, MinIP), SKIP_EMPTY, SHADING and
  // TWO_PHASES (blend two phase textures) and MULTIRES.
  static std::string VariantDefines(int blendMode, bool skipEmpty, bool shading, bool twoPhases,
                                    bool multires);
  bool UsesMultiresolution();
  bool BlendsTwoPhases() const;
  vtkTextureObject* VolumeTextureShown() const;
  const char* MapperName() const override { return "HWRC"; }
  vtkImageData* ValidatedInput() override;
  bool PrepareResources(vtkOpenGLRenderWindow* window, vtkImageData* image) override;
  void Draw(vtkRenderer* renderer, vtkVolume* volume, vtkImageData* image) override;

  vtkTimeStamp TablesTime;
  std::unique_ptr<cardio::RaycastProgram> Program;
  std::unique_ptr<cardio::RaycastVolumeTexture> VolumeTexture;
  std::unique_ptr<cardio::RaycastTransferTables> Tables;
  std::unique_ptr<cardio::RaycastEmptySpace> EmptySpace;
  std::unique_ptr<cardio::RaycastDepthTexture> Depth;
  std::unique_ptr<cardio::UpscaledTarget> Upscaled;
  std::unique_ptr<cardio::PhaseTextureSet> PhaseTextures;
  std::size_t FirstPhase = 0, SecondPhase = 0;
  double Weight = 0.0;
  std::size_t PhaseMemoryBudget = 0;
  bool PerPhaseSkipGrid = false;
  int StreamingPrefetch = PREFETCH_AUTO;
  std::optional<cardio::VoiStepPolicy> Multiresolution;
};
