#pragma once
// 3DTM: the paper's comparison renderer (its ref. [23]), 3D-texture mapping by view-aligned
// slicing. Every frame the planes perpendicular to the view direction, SliceStep voxels of the
// smallest spacing apart, are cut with the volume box on the CPU (cardio::SlicerGeometry) and
// drawn farthest first; each slice fragment samples the int16 volume trilinearly and adds the
// pre-integrated slab to the next slice along its view ray (length d / cos, so opacity is
// corrected for the slice distance), blended back to front with premultiplied colour over the
// background; the box's exit faces give the rays that meet no slice (grazing an edge) their one
// segment. Slices are not jittered, so large steps show the striping ("wood-grain") of the
// method. It shares HWRC's volume texture, tables, depth copy and ray set-up (RENDERING.md).
//
// Input: a vtkImageData of one VTK_SHORT component (HU). Colour and opacity come from the
// cardio::TransferFunction given to SetTransferFunction; composite blending only. Cropping: the
// region flags must keep one box of regions (the subvolume, a slab, ...); other flags (fence,
// cross) are refused through GetLastError, since a slab cannot be cut at more than one interval.
#include <memory>
#include <string>

#include "render/vtkCardiacVolumeMapper.h"

class vtkOpenGLRenderWindow;

namespace cardio {
class RaycastDepthTexture;
class RaycastTransferTables;
class RaycastVolumeTexture;
class SlicerProgram;
}  // namespace cardio

class vtkTextureSlicerMapper : public vtkCardiacVolumeMapper {
 public:
  static vtkTextureSlicerMapper* New();
  vtkTypeMacro(vtkTextureSlicerMapper, vtkCardiacVolumeMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  // Slice distance in voxels of the smallest spacing (d = SliceStep * min(spacing) mm).
  vtkSetClampMacro(SliceStep, double, 1e-3, 1e3);
  vtkGetMacro(SliceStep, double);

  // Slices drawn in the last frame.
  int GetSliceCount() const { return this->SliceCount; }
  // 3D texture uploads so far: one per input change, none for camera or TF changes.
  int GetVolumeUploadCount() const;

  void ReleaseGraphicsResources(vtkWindow* window) override;

 protected:
  vtkTextureSlicerMapper();
  ~vtkTextureSlicerMapper() override;

  double SliceStep = 0.5;

 private:
  vtkTextureSlicerMapper(const vtkTextureSlicerMapper&) = delete;
  void operator=(const vtkTextureSlicerMapper&) = delete;

  const char* MapperName() const override { return "3DTM"; }
  void BeginFrame() override { this->SliceCount = 0; }
  vtkImageData* ValidatedInput() override;
  bool SupportsCropping(const cardio::CroppingRegions& cropping) override;
  bool PrepareResources(vtkOpenGLRenderWindow* window, vtkImageData* image) override;
  void Draw(vtkRenderer* renderer, vtkVolume* volume, vtkImageData* image) override;

  vtkTimeStamp TablesTime;
  int SliceCount = 0;
  std::unique_ptr<cardio::SlicerProgram> Program;
  std::unique_ptr<cardio::RaycastVolumeTexture> VolumeTexture;
  std::unique_ptr<cardio::RaycastTransferTables> Tables;
  std::unique_ptr<cardio::RaycastDepthTexture> Depth;
};
