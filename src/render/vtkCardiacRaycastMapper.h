#pragma once
// HWRC: cardio4d's GPU raycaster (paper 3.3), a vtkVolumeMapper that draws in an ordinary
// vtkRenderer next to other props. One full-screen quad runs shaders/raycast.frag, which follows
// docs/RENDERING.md exactly: pixel rays from the inverse composite projection, clipped to the
// volume box in index space, the near plane, the clipping planes, the cropping box and the
// opaque depth; trilinear int16 samples; pre-integrated (front, back) segments composited front
// to back (eq. 7-8) with early ray termination; jittered start; empty-space leaps; MIP / MinIP.
//
// Input: a vtkImageData of one VTK_SHORT component (HU) with origin, spacing and direction
// matrix (SetInputData / SetInputConnection). Colour and opacity come from the
// cardio::TransferFunction given to SetTransferFunction; the vtkVolumeProperty's transfer
// functions, shading and interpolation settings are ignored.
#include <vtkVolumeMapper.h>

#include <memory>
#include <string>

#include "core/RaycastDefaults.h"
#include "core/TransferFunction.h"

class vtkOpenGLRenderWindow;
class vtkRenderWindow;

namespace cardio {
class RaycastDepthTexture;
class RaycastEmptySpace;
class RaycastProgram;
class RaycastTransferTables;
class RaycastVolumeTexture;
}  // namespace cardio

class vtkCardiacRaycastMapper : public vtkVolumeMapper {
 public:
  static vtkCardiacRaycastMapper* New();
  vtkTypeMacro(vtkCardiacRaycastMapper, vtkVolumeMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  // Copied; the tables are rebuilt when its revision() (or its nodes) differ from the last one.
  void SetTransferFunction(const cardio::TransferFunction& tf);
  const cardio::TransferFunction& GetTransferFunction() const { return this->TransferFunction; }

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
  vtkBooleanMacro(Shading, bool);
  // BlendMode: vtkVolumeMapper's COMPOSITE_BLEND, MAXIMUM_INTENSITY_BLEND or
  // MINIMUM_INTENSITY_BLEND; other modes are refused with an error at render time.

  // The fragment shader drawn (default "raycast.frag"); benchmarks use "fetch_only.frag" to
  // measure the bare trilinear sampling rate. Throws std::runtime_error for an unknown name.
  void SetFragmentShader(const std::string& name);

  // Whether `window`'s GL (3.3 or newer) builds HWRC's program; false means use SOFTRC. It makes
  // the window's context current (initialising the window if needed).
  static bool IsSupported(vtkRenderWindow* window);
  // Why the last Render() drew nothing ("" after a successful frame).
  const std::string& GetLastError() const { return this->LastError; }

  // 3D texture uploads so far: one per input change, none for camera or TF changes.
  int GetVolumeUploadCount() const;
  // Pre-integration table builds so far: one per transfer-function change.
  int GetTableBuildCount() const;

  void Render(vtkRenderer* renderer, vtkVolume* volume) override;
  void ReleaseGraphicsResources(vtkWindow* window) override;
  // Bounds of the box of voxel centres in data coordinates (the direction matrix applied).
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

 private:
  vtkCardiacRaycastMapper(const vtkCardiacRaycastMapper&) = delete;
  void operator=(const vtkCardiacRaycastMapper&) = delete;

  // The raycast.frag variant: BLEND_MODE 0/1/2 (composite, MIP, MinIP), SKIP_EMPTY, SHADING.
  static std::string VariantDefines(int blendMode, bool skipEmpty, bool shading);
  vtkImageData* ValidatedInput();
  bool PrepareResources(vtkOpenGLRenderWindow* window, vtkImageData* image);
  void Draw(vtkRenderer* renderer, vtkVolume* volume, vtkImageData* image);
  void Fail(const std::string& message);

  cardio::TransferFunction TransferFunction;
  vtkTimeStamp TransferFunctionTime;
  vtkTimeStamp TablesTime;
  std::string LastError;
  std::unique_ptr<cardio::RaycastProgram> Program;
  std::unique_ptr<cardio::RaycastVolumeTexture> VolumeTexture;
  std::unique_ptr<cardio::RaycastTransferTables> Tables;
  std::unique_ptr<cardio::RaycastEmptySpace> EmptySpace;
  std::unique_ptr<cardio::RaycastDepthTexture> Depth;
};
