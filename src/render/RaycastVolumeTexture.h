#pragma once
// HWRC's copy of the volume on the GPU (paper 3.3 i): the int16 HU voxels as one GL_R16_SNORM 3D
// texture with trilinear filtering, never widened to float, and uploaded only when the input
// changes (its MTime, its scalars' MTime or its voxel pointer), not when the camera moves.
#include <vtkSmartPointer.h>
#include <vtkTextureObject.h>
#include <vtkType.h>

#include <array>
#include <string>

class vtkImageData;
class vtkOpenGLRenderWindow;

class vtkWindow;

namespace cardio {

class RaycastVolumeTexture {
 public:
  RaycastVolumeTexture();
  ~RaycastVolumeTexture();

  // Uploads `image` (one VTK_SHORT component) unless it is already resident. Returns true when
  // it uploaded; throws std::runtime_error when the GL refuses the texture.
  bool update(vtkOpenGLRenderWindow* window, vtkImageData* image);
  vtkTextureObject* texture() const { return texture_; }
  // Creates `texture` in `window`'s context from n[0] x n[1] x n[2] int16 voxels (x fastest) as
  // GL_R16_SNORM with trilinear filtering (null `voxels`: storage only); throws
  // std::runtime_error when the GL refuses it.
  static void upload(vtkTextureObject* texture, vtkOpenGLRenderWindow* window,
                     const std::array<int, 3>& n, const void* voxels);
  int uploadCount() const { return uploads_; }
  void release(vtkWindow* window);

 private:
  bool resident(vtkImageData* image) const;

  vtkSmartPointer<vtkTextureObject> texture_;
  vtkMTimeType imageTime_ = 0, scalarsTime_ = 0;
  const void* voxels_ = nullptr;
  std::array<int, 3> dimensions_{0, 0, 0};
  int uploads_ = 0;
};

}  // namespace cardio
