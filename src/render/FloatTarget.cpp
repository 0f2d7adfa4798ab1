#include "render/FloatTarget.h"

#include <vtkFramebufferPass.h>
#include <vtkPixelBufferObject.h>
#include <vtkRenderWindow.h>
#include <vtkTextureObject.h>

#include <algorithm>

namespace cardio {

RgbaImage downloadColor(vtkRenderWindow* window, vtkFramebufferPass* target, int w, int h) {
  window->MakeCurrent();
  vtkPixelBufferObject* pbo = target->GetColorTexture()->Download();
  const float* data = static_cast<const float*>(pbo->MapPackedBuffer());
  RgbaImage image(w, h);
  std::copy(data, data + 4 * image.pixelCount(), image.rgba().begin());
  pbo->UnmapPackedBuffer();
  pbo->Delete();
  return image;
}

}  // namespace cardio
