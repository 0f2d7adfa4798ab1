#pragma once
// What our two volume mappers (HWRC raycasting, 3DTM slicing) share: the cardio transfer
// function they take instead of the vtkVolumeProperty's, the int16 HU image input, the bounds
// of its box of voxel centres, the reason the last frame drew nothing, and the order of a frame:
// check the render target, validate the input, the clipping planes (at most 16) and the cropping
// (vtkVolumeMapper's region planes, in data coordinates, and its 27 region flags), prepare the GL
// resources, draw.
#include <vtkVolumeMapper.h>

#include <optional>
#include <string>

#include "core/raycast/CroppingRegions.h"
#include "core/raycast/TransferFunction.h"

class vtkOpenGLRenderWindow;

class vtkCardiacVolumeMapper : public vtkVolumeMapper {
 public:
  vtkTypeMacro(vtkCardiacVolumeMapper, vtkVolumeMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  // Copied; renderers rebuild their tables when it changes (TransferFunctionTime).
  void SetTransferFunction(const cardio::TransferFunction& tf);
  const cardio::TransferFunction& GetTransferFunction() const { return this->TransferFunction; }

  // Why the last Render() drew nothing ("" after a successful frame).
  const std::string& GetLastError() const { return this->LastError; }

  // One frame: RenderTarget's checks, then ValidatedInput, PrepareResources and Draw; any step
  // that fails leaves the frame undrawn with GetLastError saying why.
  void Render(vtkRenderer* renderer, vtkVolume* volume) final;

  // Bounds of the box of voxel centres in data coordinates (the direction matrix applied).
  double* GetBounds() override;
  void GetBounds(double bounds[6]) override { vtkVolumeMapper::GetBounds(bounds); }

 protected:
  vtkCardiacVolumeMapper();
  ~vtkCardiacVolumeMapper() override;

  // Records (and reports once) why this frame is not drawn.
  void Fail(const std::string& message);
  // The updated input if it is a vtkImageData of one VTK_SHORT component, else Fail()s with a
  // message starting with `mapperName` and returns null.
  vtkImageData* Int16Input(const std::string& mapperName);

  // The name errors start with ("HWRC", "3DTM").
  virtual const char* MapperName() const = 0;
  // Called first in every frame, before anything can fail.
  virtual void BeginFrame() {}
  // The image to draw, or null after Fail().
  virtual vtkImageData* ValidatedInput() = 0;
  // Whether this mapper draws `cropping`; false after Fail() saying why not.
  virtual bool SupportsCropping(const cardio::CroppingRegions&) { return true; }
  // Uploads what changed; false after Fail().
  virtual bool PrepareResources(vtkOpenGLRenderWindow* window, vtkImageData* image) = 0;
  virtual void Draw(vtkRenderer* renderer, vtkVolume* volume, vtkImageData* image) = 0;

  cardio::TransferFunction TransferFunction;
  vtkTimeStamp TransferFunctionTime;
  std::string LastError;
  // This frame's cropping regions; none when Cropping is off.
  std::optional<cardio::CroppingRegions> FrameCropping;

 private:
  // Sets FrameCropping; false after Fail() for unusable planes or flags, an unsupported
  // cropping or too many clipping planes.
  bool ValidateCuts();

  vtkCardiacVolumeMapper(const vtkCardiacVolumeMapper&) = delete;
  void operator=(const vtkCardiacVolumeMapper&) = delete;
};
