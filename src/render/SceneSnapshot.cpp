#include "render/SceneSnapshot.h"

#include <algorithm>

#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include "render/CardiacScene.h"
#include "render/FloatTarget.h"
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
  return readWindow(window_, width_, height_);
}

}  // namespace cardio
