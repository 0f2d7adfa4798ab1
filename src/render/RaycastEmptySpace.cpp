#include "render/RaycastEmptySpace.h"

#include <vtkImageData.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkTextureObject.h>
#include <vtk_glew.h>

#include <stdexcept>

#include "io/volume/VtkImageConversion.h"

namespace cardio {

RaycastEmptySpace::RaycastEmptySpace() : flags_(vtkSmartPointer<vtkTextureObject>::New()) {}
RaycastEmptySpace::~RaycastEmptySpace() = default;

void RaycastEmptySpace::update(vtkOpenGLRenderWindow* window, vtkImageData* image,
                               int volumeUploads, const TransferFunction& tf, vtkMTimeType tfTime,
                               double huMargin) {
  const bool newGrid = !grid_ || volumeUploads != gridUploads_;
  // The grid reads a cardio::Volume; the int16 copy lives only while the block ranges are taken.
  if (newGrid) {
    grid_ = std::make_unique<EmptySpaceGrid>(fromVtkImage(image, "HWRC input"));
    gridUploads_ = volumeUploads;
  }
  const bool resident = flags_->GetHandle() && flags_->GetContext() == window;
  if (!newGrid && resident && tfTime == classifiedTime_) return;
  grid_->classify(tf, huMargin);
  classifiedTime_ = tfTime;
  uploadFlags(flags_, window, grid_->blockCounts(), grid_->emptyFlags());
}

void RaycastEmptySpace::uploadFlags(vtkTextureObject* texture, vtkOpenGLRenderWindow* window,
                                    const std::array<int, 3>& counts,
                                    const std::vector<std::uint8_t>& empty) {
  texture->SetContext(window);
  texture->SetInternalFormat(GL_R8);
  texture->SetFormat(GL_RED);
  texture->SetDataType(GL_UNSIGNED_BYTE);
  texture->SetMinificationFilter(vtkTextureObject::Nearest);
  texture->SetMagnificationFilter(vtkTextureObject::Nearest);
  // One byte per block; normalised, an empty block reads 1.0 in the shader.
  std::vector<std::uint8_t> texels(empty.size());
  for (std::size_t b = 0; b < empty.size(); ++b) texels[b] = empty[b] ? 255 : 0;
  if (!texture->Create3DFromRaw(counts[0], counts[1], counts[2], 1, VTK_UNSIGNED_CHAR,
                                texels.data()))
    throw std::runtime_error("HWRC: the GL refused the empty-space block texture");
}

void RaycastEmptySpace::release(vtkWindow* window) {
  flags_->ReleaseGraphicsResources(window);
  classifiedTime_ = 0;
}

}  // namespace cardio
