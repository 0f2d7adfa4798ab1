#include "render/FloatTarget.h"

#include <vtkFloatArray.h>
#include <vtkFramebufferPass.h>
#include <vtkNew.h>
#include <vtkPixelBufferObject.h>
#include <vtkRenderPass.h>
#include <vtkRenderStepsPass.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkTextureObject.h>

#include <algorithm>

namespace cardio {

RgbaImage readWindow(vtkRenderWindow* window, int w, int h) {
  vtkNew<vtkFloatArray> pixels;
  window->GetRGBAPixelData(0, 0, w - 1, h - 1, 0, pixels);
  RgbaImage image(w, h);
  std::copy(pixels->GetPointer(0), pixels->GetPointer(0) + 4 * image.pixelCount(),
            image.rgba().begin());
  return image;
}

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

RgbaImage renderFloat(vtkRenderer* renderer) {
  // Our raycaster places its rays by window coordinates, so the view is drawn as if it were the
  // whole window (its size, viewport 0..1), then the window and the viewport are put back.
  vtkRenderWindow* window = renderer->GetRenderWindow();
  int width = 0, height = 0, x = 0, y = 0;
  renderer->GetTiledSizeAndOrigin(&width, &height, &x, &y);
  const int windowWidth = window->GetSize()[0], windowHeight = window->GetSize()[1];
  double viewport[4];
  renderer->GetViewport(viewport);
  vtkNew<vtkRenderStepsPass> steps;
  vtkNew<vtkFramebufferPass> target;
  target->SetDelegatePass(steps);
  target->SetColorFormat(vtkTextureObject::Float32);
  target->SetDepthFormat(vtkTextureObject::Float32);
  const vtkSmartPointer<vtkRenderPass> previous = renderer->GetPass();
  renderer->SetPass(target);
  renderer->SetViewport(0, 0, 1, 1);
  window->SetSize(width, height);
  window->Render();
  window->WaitForCompletion();
  RgbaImage image = downloadColor(window, target, width, height);
  window->SetSize(windowWidth, windowHeight);
  renderer->SetViewport(viewport);
  renderer->SetPass(previous);
  target->ReleaseGraphicsResources(window);
  return image;
}

}  // namespace cardio
