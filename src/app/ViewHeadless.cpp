#include "ViewHeadless.h"

#include <vtkPNGWriter.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkWindowToImageFilter.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <stdexcept>

#include "render/CardiacScene.h"
#include "render/SharedXDisplay.h"

namespace cardio {

bool haveXDisplay() {
  const char* display = std::getenv("DISPLAY");
  return display && *display;
}

std::vector<std::size_t> headlessPhases(std::size_t phaseCount, int frames) {
  const std::size_t n =
      frames <= 0 ? phaseCount : std::min(phaseCount, static_cast<std::size_t>(frames));
  std::vector<std::size_t> phases;
  for (std::size_t i = 0; i < n; ++i) phases.push_back(i * phaseCount / n);
  return phases;
}

std::vector<std::string> renderHeadless(CardiacScene& scene, const HeadlessViewOptions& options) {
  namespace fs = std::filesystem;
  std::error_code error;
  fs::create_directories(options.outDir, error);
  if (error || !fs::is_directory(options.outDir))
    throw std::runtime_error("cannot create output folder " + options.outDir + ": " +
                             error.message());

  auto window = vtkSmartPointer<vtkRenderWindow>::New();

  attachSharedXDisplay(window);
  window->SetOffScreenRendering(1);
  // HWRC reads the opaque depth, which it does not get from a multisampled framebuffer.
  window->SetMultiSamples(0);
  window->SetSize(options.width, options.height);
  window->AddRenderer(scene.renderer());
  const std::string unsupported = scene.fallBackIfUnsupported(window);
  if (!unsupported.empty()) std::cerr << "view: " << unsupported << "\n";
  std::vector<std::string> written;
  for (std::size_t k : headlessPhases(scene.phaseCount(), options.frames)) {
    scene.showPhase(k);
    window->Render();
    const std::string failed = scene.fallBackOnFrameError();
    if (!failed.empty()) {
      std::cerr << "view: " << failed << "\n";
      window->Render();
    }
    auto grab = vtkSmartPointer<vtkWindowToImageFilter>::New();
    grab->SetInput(window);
    grab->SetInputBufferTypeToRGB();
    grab->ReadFrontBufferOff();
    grab->Update();
    char name[32];
    std::snprintf(name, sizeof name, "phase_%02zu.png", k);
    const std::string path = (fs::path(options.outDir) / name).string();
    auto writer = vtkSmartPointer<vtkPNGWriter>::New();
    writer->SetFileName(path.c_str());
    writer->SetInputConnection(grab->GetOutputPort());
    writer->Write();
    if (writer->GetErrorCode() != 0 || !fs::exists(path) || fs::file_size(path) == 0)
      throw std::runtime_error("cannot write " + path);
    written.push_back(path);
  }
  window->RemoveRenderer(scene.renderer());
  return written;
}

}  // namespace cardio
