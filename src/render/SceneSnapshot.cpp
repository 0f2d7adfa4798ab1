#include "render/SceneSnapshot.h"

#include <algorithm>

#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include "render/CardiacScene.h"
#include "render/SharedXDisplay.h"

namespace cardio {

SceneSnapshot::SceneSnapshot(CardiacScene& scene, int width, int height)
    : scene_(scene),
      window_(vtkSmartPointer<vtkRenderWindow>::New()),
      width_(width),
      height_(height) {
  attachSharedXDisplay(window_);
  window_->SetOffScreenRendering(1);
  // HWRC reads the opaque depth, which it does not get from a multisampled framebuffer.
  window_->SetMultiSamples(0);
  window_->SetSize(width, height);
  window_->AddRenderer(scene.renderer());
  notice_ = scene.fallBackIfUnsupported(window_);
}

SceneSnapshot::~SceneSnapshot() { window_->RemoveRenderer(scene_.renderer()); }

RgbaImage SceneSnapshot::render() {
  window_->Render();
  const std::string failed = scene_.fallBackOnFrameError();
  if (!failed.empty()) {
    notice_ = failed;
    window_->Render();
  }
  vtkNew<vtkFloatArray> pixels;
  window_->GetRGBAPixelData(0, 0, width_ - 1, height_ - 1, 0, pixels);
  RgbaImage image(width_, height_);
  std::copy(pixels->GetPointer(0), pixels->GetPointer(0) + 4 * image.pixelCount(),
            image.rgba().begin());
  return image;
}

}  // namespace cardio
