// The transfer-function editor's path into the renderer while the heart beats: each edit given
// to CardiacScene::setTransferFunction rebuilds HWRC's transfer tables once and uploads no
// volume, the image follows the edit, and the time a change adds to a frame is printed (a
// figure for docs/TF-EDITOR.md, measured side by side with unchanged frames; no threshold).
// The chamber surface shows in the 3D view where the volume lets it (needs an X display).
#include <gtest/gtest.h>

#include <vtkActor.h>
#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkVolume.h>
#include <vtkWindowToImageFilter.h>

#include <chrono>
#include <iostream>

#include "core/analysis/ChamberSeedFinder.h"
#include "core/phantom/HeartPhantom.h"
#include "core/Median.h"
#include "core/raycast/PreIntegrationTable.h"
#include "core/raycast/RaycastDefaults.h"
#include "core/raycast/TransferFunctionEdit.h"
#include "core/analysis/VentricularFunction.h"
#include "render/CardiacScene.h"
#include "render/ChamberSurface.h"
#include "render/SharedXDisplay.h"
#include "support/WindowRgb.h"
#include "render/vtkCardiacRaycastMapper.h"

namespace cardio {
namespace {

struct Window {
  vtkSmartPointer<vtkRenderWindow> window = vtkSmartPointer<vtkRenderWindow>::New();
  vtkRenderer* renderer;
  Window(vtkRenderer* r, int size) : renderer(r) {
    attachSharedXDisplay(window);
    window->SetOffScreenRendering(1);
    window->SetMultiSamples(0);
    window->SetSize(size, size);
    window->AddRenderer(renderer);
  }
  ~Window() { window->RemoveRenderer(renderer); }
  double renderMs() {
    const auto begin = std::chrono::steady_clock::now();
    window->Render();
    window->WaitForCompletion();
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - begin)
        .count();
  }
  std::vector<unsigned char> rgb() { return renderedRgb(window); }
};

const PhaseSeries& phantom() {
  static const PhaseSeries series =
      HeartPhantom(PhantomOptions::parse("size=96,phases=4")).generate();
  return series;
}

TEST(TfEditing, AnEditRebuildsTheTablesOnceAndUploadsNoVolume) {
  CardiacScene scene(phantom());
  scene.setCropToHeart(true);
  scene.resetCamera();
  Window view(scene.renderer(), 128);
  auto* hwrc = vtkCardiacRaycastMapper::SafeDownCast(scene.volume()->GetMapper());
  ASSERT_NE(hwrc, nullptr);
  const auto before = view.rgb();
  const int uploads = hwrc->GetVolumeUploadCount(), builds = hwrc->GetTableBuildCount();
  EXPECT_EQ(uploads, 4);
  // Drag the cardiac preset's 300 HU point (index 4) up and down while the phases go on.
  TransferFunctionEdit edit(scene.transferFunction());
  std::vector<double> changed, unchanged;
  constexpr int kFrames = 6;
  for (int f = 0; f < kFrames; ++f) {
    scene.showPhase(static_cast<std::size_t>(f % 4));
    unchanged.push_back(view.renderMs());
    edit.moveOpacityPoint(4, 300 + 5 * f, 0.05 + 0.05 * f);
    scene.setTransferFunction(edit.transferFunction());
    changed.push_back(view.renderMs());
  }
  EXPECT_EQ(hwrc->GetVolumeUploadCount(), uploads);
  EXPECT_EQ(hwrc->GetTableBuildCount(), builds + kFrames);
  // The last edit left the point at 0.6 opacity instead of 0.35: the image differs.
  EXPECT_NE(view.rgb(), before);
  // setTransferFunction alone (CPU side: the VTK property for vtk-gpu), then the frame.
  std::vector<double> setMs;
  for (int f = 0; f < kFrames; ++f) {
    edit.moveOpacityPoint(4, 300 + 5 * f, 0.3);
    const auto begin = std::chrono::steady_clock::now();
    scene.setTransferFunction(edit.transferFunction());
    setMs.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - begin)
            .count());
    view.renderMs();
  }
  // Of that, the pre-integrated table HWRC rebuilds on the CPU (the rest is its upload and the
  // empty-space reclassification).
  std::vector<double> tableMs;
  for (int f = 0; f < kFrames; ++f) {
    const auto begin = std::chrono::steady_clock::now();
    const PreIntegrationTable table(edit.transferFunction(), kPreIntegrationSize, -1024, 3071);
    tableMs.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - begin)
            .count());
  }
  std::cout << "tf change, 128x128 HWRC frame, 96^3 x 4 phases: frame without a change "
            << median(unchanged) << " ms, with one " << median(changed) << " ms (+"
            << median(changed) - median(unchanged) << " ms), setTransferFunction " << median(setMs)
            << " ms, pre-integrated table " << median(tableMs) << " ms (medians of " << kFrames
            << ")\n";
}

TEST(TfEditing, TheChamberSurfaceShowsThroughAClearVolume) {
  TransferFunction clear;
  clear.addOpacity(-1024, 0.0);
  clear.addColor(-1024, {1, 1, 1});
  CardiacScene scene(phantom(), clear);
  scene.resetCamera();
  Window view(scene.renderer(), 128);
  const auto empty = view.rgb();
  BloodPoolOptions options;
  options.keepMask = true;
  const auto seed = ChamberSeedFinder(phantom().phase(0).volume).seed("lv");
  ASSERT_TRUE(seed);
  const ChamberFunction f = VentricularFunction::measure(phantom(), *seed, options);
  ChamberSurface surface;
  std::vector<vtkSmartPointer<vtkPolyData>> surfaces;
  for (const auto& m : f.masks) surfaces.push_back(ChamberSurface::build(m, phantom().geometry()));
  surface.setSurfaces(surfaces);
  surface.setOpacity(1.0);
  surface.setVisible(true);
  scene.renderer()->AddActor(surface.actor());
  auto lit = [&](const std::vector<unsigned char>& rgb) {
    int n = 0;
    for (std::size_t p = 0; p + 2 < rgb.size(); p += 3)
      n += rgb[p] > empty[p] + 40 && rgb[p] > rgb[p + 2] + 40;  // reddish over the background
    return n;
  };
  const int diastole = lit(view.rgb());
  surface.showPhase(f.phaseEs);
  const int systole = lit(view.rgb());
  std::cout << "surface pixels: ED " << diastole << ", ES " << systole << " of 16384\n";
  EXPECT_GT(diastole, 200);
  // The smaller chamber at end-systole covers fewer pixels.
  EXPECT_LT(systole, diastole);
  scene.renderer()->RemoveActor(surface.actor());
}

}  // namespace
}  // namespace cardio
