#include "render/RaycastEmptySpace.h"

#include <vtkImageData.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkTextureObject.h>
#include <vtk_glew.h>

#include <stdexcept>

#include "io/VtkImageConversion.h"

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
  const auto& n = grid_->blockCounts();
  flags_->SetContext(window);
  flags_->SetInternalFormat(GL_R8);
  flags_->SetFormat(GL_RED);
  flags_->SetDataType(GL_UNSIGNED_BYTE);
  flags_->SetMinificationFilter(vtkTextureObject::Nearest);
  flags_->SetMagnificationFilter(vtkTextureObject::Nearest);
  // One byte per block, 1 = empty; normalised it reads 1.0 in the shader.
  std::vector<std::uint8_t> texels(grid_->emptyFlags().begin(), grid_->emptyFlags().end());
  for (auto& t : texels) t = t ? 255 : 0;
  if (!flags_->Create3DFromRaw(n[0], n[1], n[2], 1, VTK_UNSIGNED_CHAR, texels.data()))
    throw std::runtime_error("HWRC: the GL refused the empty-space block texture");
}

void RaycastEmptySpace::release(vtkWindow* window) {
  flags_->ReleaseGraphicsResources(window);
  classifiedTime_ = 0;
}

}  // namespace cardio
