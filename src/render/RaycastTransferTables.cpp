#include "render/RaycastTransferTables.h"

#include <vtkOpenGLRenderWindow.h>
#include <vtkTextureObject.h>
#include <vtk_glew.h>

#include <stdexcept>

#include "core/raycast/PreIntegrationTable.h"

namespace cardio {

RaycastTransferTables::RaycastTransferTables()
    : preIntegrated_(vtkSmartPointer<vtkTextureObject>::New()),
      classification_(vtkSmartPointer<vtkTextureObject>::New()) {}
RaycastTransferTables::~RaycastTransferTables() = default;

std::vector<float> RaycastTransferTables::classificationTexels(const TransferFunction& tf) {
  std::vector<float> texels(4 * static_cast<std::size_t>(kClassificationSize));
  for (int i = 0; i < kClassificationSize; ++i) {
    const double hu = kHuMin + (kHuMax - kHuMin) * i / (kClassificationSize - 1);
    const Rgb c = tf.color(hu);
    for (int ch = 0; ch < 3; ++ch) texels[4 * i + ch] = static_cast<float>(c[ch]);
    texels[4 * i + 3] = static_cast<float>(tf.opacity(hu));
  }
  return texels;
}

void RaycastTransferTables::upload(vtkTextureObject* texture, vtkOpenGLRenderWindow* window,
                                   int width, int height, const std::vector<float>& texels) {
  texture->SetContext(window);
  texture->SetInternalFormat(GL_RGBA32F);
  texture->SetFormat(GL_RGBA);
  texture->SetDataType(GL_FLOAT);
  texture->SetWrapS(vtkTextureObject::ClampToEdge);
  texture->SetWrapT(vtkTextureObject::ClampToEdge);
  texture->SetMinificationFilter(vtkTextureObject::Linear);
  texture->SetMagnificationFilter(vtkTextureObject::Linear);
  if (!texture->Create2DFromRaw(width, height, 4, VTK_FLOAT, const_cast<float*>(texels.data())))
    throw std::runtime_error("HWRC: the GL refused an RGBA32F transfer-function table");
}

bool RaycastTransferTables::update(vtkOpenGLRenderWindow* window, const TransferFunction& tf) {
  std::vector<float> classification = classificationTexels(tf);
  const bool current = preIntegrated_->GetHandle() && preIntegrated_->GetContext() == window &&
                       tf.revision() == revision_ && classification == classificationTexels_;
  if (current) return false;
  const PreIntegrationTable table(tf, kPreIntegrationSize, kHuMin, kHuMax);
  upload(preIntegrated_, window, kPreIntegrationSize, kPreIntegrationSize, table.texels());
  upload(classification_, window, kClassificationSize, 1, classification);
  classificationTexels_ = std::move(classification);
  revision_ = tf.revision();
  ++builds_;
  return true;
}

void RaycastTransferTables::release(vtkWindow* window) {
  preIntegrated_->ReleaseGraphicsResources(window);
  classification_->ReleaseGraphicsResources(window);
  revision_ = 0;
}

}  // namespace cardio
