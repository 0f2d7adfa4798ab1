#include "render/RaycastVolumeTexture.h"

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkPointData.h>
#include <vtkTextureObject.h>
#include <vtk_glew.h>

#include <stdexcept>

namespace cardio {

RaycastVolumeTexture::RaycastVolumeTexture() = default;
RaycastVolumeTexture::~RaycastVolumeTexture() = default;

bool RaycastVolumeTexture::resident(vtkImageData* image) const {
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  return texture_ && texture_->GetHandle() && imageTime_ == image->GetMTime() &&
         scalarsTime_ == scalars->GetMTime() && voxels_ == scalars->GetVoidPointer(0) &&
         dimensions_ == std::array<int, 3>{image->GetDimensions()[0], image->GetDimensions()[1],
                                           image->GetDimensions()[2]};
}

bool RaycastVolumeTexture::update(vtkOpenGLRenderWindow* window, vtkImageData* image) {
  if (resident(image) && texture_->GetContext() == window) return false;
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  if (!texture_) texture_ = vtkSmartPointer<vtkTextureObject>::New();
  const int* n = image->GetDimensions();
  upload(texture_, window, {n[0], n[1], n[2]}, scalars->GetVoidPointer(0));
  imageTime_ = image->GetMTime();
  scalarsTime_ = scalars->GetMTime();
  voxels_ = scalars->GetVoidPointer(0);
  dimensions_ = {n[0], n[1], n[2]};
  ++uploads_;
  return true;
}

void RaycastVolumeTexture::upload(vtkTextureObject* texture, vtkOpenGLRenderWindow* window,
                                  const std::array<int, 3>& n, const void* voxels) {
  texture->SetContext(window);
  // Signed normalised 16 bit keeps every HU exactly and filters in hardware: HU = texel * 32767.
  texture->SetInternalFormat(GL_R16_SNORM);
  texture->SetFormat(GL_RED);
  texture->SetDataType(GL_SHORT);
  texture->SetWrapS(vtkTextureObject::ClampToEdge);
  texture->SetWrapT(vtkTextureObject::ClampToEdge);
  texture->SetWrapR(vtkTextureObject::ClampToEdge);
  texture->SetMinificationFilter(vtkTextureObject::Linear);
  texture->SetMagnificationFilter(vtkTextureObject::Linear);
  if (!texture->Create3DFromRaw(n[0], n[1], n[2], 1, VTK_SHORT, const_cast<void*>(voxels)))
    throw std::runtime_error("HWRC: the GL refused a " + std::to_string(n[0]) + "x" +
                             std::to_string(n[1]) + "x" + std::to_string(n[2]) +
                             " int16 3D texture (too large for this GPU?)");
}

void RaycastVolumeTexture::release(vtkWindow* window) {
  if (texture_) texture_->ReleaseGraphicsResources(window);
  voxels_ = nullptr;
}

}  // namespace cardio
