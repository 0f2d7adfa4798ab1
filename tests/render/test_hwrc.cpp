// HWRC (vtkCardiacRaycastMapper) against SOFTRC at equal settings, per docs/RENDERING.md: both
// must agree within 1e-3/255 RMSE over the volume's footprint (docs/BENCHMARKS.md). The renderer
// draws through a vtkFramebufferPass into an RGBA32F target, so the float images are compared as
// they are; one test also checks the plain 8-bit window, against SOFTRC rounded to 8 bits (one
// level at most).
#include <gtest/gtest.h>

#include "render/HwrcTestScene.h"
#include "render/RayExtremeCheck.h"

namespace cardio {
namespace {

TEST(Hwrc, IsSupportedOnThisGl) {
  vtkNew<vtkRenderWindow> window;
  attachSharedXDisplay(window);
  window->SetOffScreenRendering(1);
  EXPECT_TRUE(vtkCardiacRaycastMapper::IsSupported(window));
}

TEST(Hwrc, PhantomMatchesSoftrcWithJitterAndSkipping) {
  const Volume v = phantom({48, 44, 40});
  HwrcScene scene(v, 128, 128);
  scene.mapper()->SetJitter(true);
  expectAgreement(scene, v, cardiacTf());
}

TEST(Hwrc, EightBitWindowMatchesRoundedSoftrc) {
  const Volume v = phantom({48, 44, 40});
  HwrcScene scene(v, 128, 128, false);
  expectAgreement(scene, v, cardiacTf());
}

// VTK windows are multisampled by default: HWRC cannot take the opaque depth from one, and must
// say so rather than silently draw nothing.
TEST(Hwrc, MultisampledWindowIsReportedNotSilentlyBlank) {
  const Volume v = phantom({48, 44, 40});
  HwrcScene scene(v, 64, 64, false);
  scene.window()->SetMultiSamples(4);
  scene.render();
  EXPECT_NE(scene.mapper()->GetLastError().find("SetMultiSamples(0)"), std::string::npos)
      << scene.mapper()->GetLastError();
  scene.window()->SetMultiSamples(0);
  scene.render();
  EXPECT_TRUE(scene.mapper()->GetLastError().empty()) << scene.mapper()->GetLastError();
}

TEST(Hwrc, ParallelProjectionMatchesSoftrc) {
  const Volume v = phantom({40, 40, 36});
  HwrcScene scene(v, 112, 96);
  setupCamera(scene.camera(), v.geometry(), ViewSpec{-50.0, 35.0, 1.2, true});
  expectAgreement(scene, v, cardiacTf());
}

TEST(Hwrc, OpacityNearOneInOneStepMatchesSoftrc) {
  const Volume v = phantom({32, 32, 32});
  HwrcScene scene(v, 96, 96);
  TransferFunction tf;
  tf.addOpacity(-1024, 0.0);
  tf.addOpacity(0, 1.0);
  tf.addColor(-1024, {1.0, 0.5, 0.2});
  tf.addColor(3071, {0.3, 0.9, 1.0});
  scene.mapper()->SetTransferFunction(tf);
  scene.mapper()->SetSampleStep(3.0);
  expectAgreement(scene, v, tf);
}

TEST(Hwrc, TinyStepStaysFiniteAndMatchesSoftrc) {
  const Volume v = phantom({8, 8, 8});
  HwrcScene scene(v, 24, 24);
  TransferFunction tf;
  tf.addOpacity(-1024, 0.0);
  tf.addOpacity(-500, 0.05);
  tf.addOpacity(3071, 0.3);
  tf.addColor(-1024, {0.9, 0.8, 0.7});
  scene.mapper()->SetTransferFunction(tf);
  scene.mapper()->SetSampleStep(1e-3);
  expectAgreement(scene, v, tf);
}

TEST(Hwrc, CameraInsideTheVolumeMatchesSoftrc) {
  const Volume v = phantom({48, 48, 48});
  HwrcScene scene(v, 96, 96);
  vtkCamera* camera = scene.camera();
  const Vec3 centre = v.geometry().voxelToWorld({24, 30, 24});
  camera->SetPosition(centre.data());
  camera->SetFocalPoint(centre[0] + 10, centre[1] - 40, centre[2] + 5);
  camera->SetViewUp(0, 0, 1);
  camera->SetClippingRange(0.5, 200.0);
  expectAgreement(scene, v, cardiacTf());
}

TEST(Hwrc, RaysGrazingTheBoxEdgeMatchSoftrc) {
  const Volume v = phantom({33, 33, 33});
  HwrcScene scene(v, 64, 64);
  // Parallel view straight down z, with the box face planes through pixel centres.
  vtkCamera* camera = scene.camera();
  const Vec3 c = v.geometry().voxelToWorld({16, 16, 16});
  camera->ParallelProjectionOn();
  camera->SetFocalPoint(c.data());
  camera->SetPosition(c[0], c[1], c[2] + 100.0);
  camera->SetViewUp(0, 1, 0);
  // Pixel step 16 / 23.5 mm: the centres of pixels 8 and 55 lie 0.05 voxel from the faces
  // x, y = 0 and 32, and a 0.3 degree tilt makes those rays cross the faces at grazing angles.
  camera->SetFocalPoint(c[0] + 0.05, c[1] + 0.05, c[2]);
  camera->SetPosition(c[0] + 0.05 + 100.0 * std::tan(0.3 * M_PI / 180), c[1] + 0.05, c[2] + 100.0);
  camera->SetParallelScale(32.0 * 16.0 / 23.5);
  camera->SetClippingRange(1.0, 300.0);
  expectAgreement(scene, v, cardiacTf());
}

TEST(Hwrc, AnisotropicSpacingMatchesSoftrc) {
  const Volume v = phantom({56, 56, 18}, {0.35, 0.35, 1.25});
  HwrcScene scene(v, 112, 112);
  setupCamera(scene.camera(), v.geometry(), ViewSpec{60.0, 10.0, 1.0, false});
  expectAgreement(scene, v, cardiacTf());
}

TEST(Hwrc, ObliqueDirectionMatrixMatchesSoftrc) {
  const Volume v = phantom({40, 36, 32}, {0.8, 1.0, 1.3}, obliqueDirection());
  HwrcScene scene(v, 112, 112);
  expectAgreement(scene, v, cardiacTf());
}

TEST(Hwrc, EmptyTransferFunctionGivesExactlyTheBackground) {
  const Volume v = phantom({32, 32, 32});
  HwrcScene scene(v, 64, 64);
  TransferFunction tf;
  tf.addOpacity(-1024, 0.0);
  tf.addColor(-1024, {1.0, 1.0, 1.0});
  scene.mapper()->SetTransferFunction(tf);
  for (bool skip : {false, true}) {
    scene.mapper()->SetEmptySpaceSkipping(skip);
    const RgbaImage hw = scene.render();
    for (std::size_t p = 0; p < hw.pixelCount(); ++p)
      for (int ch = 0; ch < 3; ++ch)
        ASSERT_FLOAT_EQ(hw.rgba()[4 * p + ch], static_cast<float>(kBackground[ch]));
  }
}

// A single slice along each axis renders as a slab one spacing thick (RENDERING.md, Geometry),
// seen obliquely through its face: not empty, and within the contract's 0.5/255 of SOFTRC.
TEST(Hwrc, OneVoxelThickVolumeIsASlabOneSpacingThick) {
  struct Case {
    std::array<int, 3> dims;
    Vec3 spacing;
    ViewSpec view;
  };
  for (const Case& c : {Case{{32, 32, 1}, {1, 1, 4}, {20, -70, 1, false}},
                        Case{{32, 1, 32}, {1, 4, 1}, {20, 10, 1, false}},
                        Case{{1, 32, 32}, {4, 1, 1}, {110, 10, 1, false}}}) {
    const Volume v = phantom(c.dims, c.spacing);
    HwrcScene scene(v, 64, 64);
    setupCamera(scene.camera(), v.geometry(), c.view);
    expectAgreement(scene, v, cardiacTf(), BlendMode::Composite);
    scene.mapper()->SetBlendModeToMaximumIntensity();
    expectAgreement(scene, v, cardiacTf(), BlendMode::Mip);
  }
}

TEST(Hwrc, MaximumIntensityProjectionMatchesSoftrc) {
  const Volume v = phantom({40, 40, 40});
  HwrcScene scene(v, 96, 96);
  scene.mapper()->SetBlendModeToMaximumIntensity();
  expectAgreement(scene, v, cardiacTf(), BlendMode::Mip);
}

// The GLSL MIP and MinIP (shaders/line_extreme.glsl) against brute force along each ray, as
// SOFTRC's are: on an anisotropic noise volume where samples miss the peaks. The HU comes back
// through the classification texture (linear in HU: exact up to its filtering, 0.05 HU here).
TEST(Hwrc, MipAndMinIpAreTheFieldsExtremeAlongEachRay) {
  const Volume v = noiseVolume({20, 18, 12}, {1.7, 1.7, 2.5}, 5);
  HwrcScene scene(v, 48, 48);
  setupCamera(scene.camera(), v.geometry(), ViewSpec{35, -25, 1.2, false});
  scene.renderer()->SetBackground(0, 0, 0);
  scene.mapper()->SetTransferFunction(linearOpacityTf());
  for (bool maximum : {true, false}) {
    if (maximum)
      scene.mapper()->SetBlendModeToMaximumIntensity();
    else
      scene.mapper()->SetBlendModeToMinimumIntensity();
    const RgbaImage image = scene.render();
    ASSERT_TRUE(scene.mapper()->GetLastError().empty()) << scene.mapper()->GetLastError();
    const RayExtremeResult r = checkRayExtremes(v, rayCamera(scene.camera(), 48, 48), image,
                                                maximum, scene.mapper()->GetSampleStep(), 0.05);
    EXPECT_GT(r.pixels, 100);
    EXPECT_GT(r.sampledBelow, r.pixels / 4);
    std::cout << "[ hwrc ] " << (maximum ? "MIP" : "MinIP") << ": " << r.pixels << " rays, worst "
              << r.worst << " HU beyond the brute-force bound; sampled at the "
              << "step, " << r.sampledBelow << " would read over 1 HU short\n";
  }
}

TEST(Hwrc, MinimumIntensityProjectionMatchesSoftrc) {
  // Tissue filling the whole box, with air pockets (lung-like) for the minimum to find.
  Volume v = phantom({40, 40, 40});
  for (int k = 0; k < 40; ++k)
    for (int j = 0; j < 40; ++j)
      for (int i = 0; i < 40; ++i) {
        const double r2 = (i - 14) * (i - 14) + (j - 22) * (j - 22) + (k - 20) * (k - 20);
        if (v.at(i, j, k) < -500) v.at(i, j, k) = static_cast<int16_t>(20 + (i * 7 + j * 3) % 40);
        if (r2 < 60) v.at(i, j, k) = static_cast<int16_t>(-850 + 4 * r2);
      }
  HwrcScene scene(v, 96, 96);
  TransferFunction tf;  // air pockets bright, tissue faint
  tf.addOpacity(-1024, 0.9);
  tf.addOpacity(-300, 0.4);
  tf.addOpacity(100, 0.1);
  tf.addColor(-1024, {0.2, 0.5, 1.0});
  tf.addColor(100, {1.0, 0.9, 0.8});
  scene.mapper()->SetTransferFunction(tf);
  scene.mapper()->SetBlendModeToMinimumIntensity();
  expectAgreement(scene, v, tf, BlendMode::MinIp);
}

TEST(Hwrc, EmptySpaceSkippingChangesLessThanOneLevel) {
  const Volume v = phantom({64, 56, 48});
  HwrcScene scene(v, 128, 128);
  scene.mapper()->SetJitter(true);
  // Classify for "bone" first, then switch to "cardiac" (which sees more) while skipping is off:
  // turning skipping on again must re-classify, else visible blocks would be skipped.
  scene.mapper()->SetTransferFunction(transferFunctionPreset("bone"));
  scene.render();
  scene.mapper()->SetEmptySpaceSkipping(false);
  scene.mapper()->SetTransferFunction(cardiacTf());
  const RgbaImage off = scene.render();
  scene.mapper()->SetEmptySpaceSkipping(true);
  const RgbaImage on = scene.render();
  EXPECT_LT(maxDiff255(on, off), 1.0);  // RENDERING.md's bound
  // Blocks are classified with the table's bin width as margin, so a skipped segment's table
  // entries are exactly zero: only float reordering between the two program variants remains.
  EXPECT_LT(maxDiff255(on, off), 0.01);
  EXPECT_GT(coverage(on), 0.05);
  std::cout << "[ hwrc ] skipping on/off: max " << maxDiff255(on, off) << "/255\n";
}

TEST(Hwrc, UploadsOnlyWhenTheInputChanges) {
  const Volume v = phantom({32, 32, 32});
  HwrcScene scene(v, 64, 64);
  scene.render();
  EXPECT_EQ(scene.mapper()->GetVolumeUploadCount(), 1);
  EXPECT_EQ(scene.mapper()->GetTableBuildCount(), 1);
  for (int i = 0; i < 3; ++i) {
    scene.camera()->Azimuth(20);
    scene.render();
  }
  scene.mapper()->SetTransferFunction(cardiacTf());  // same function again: no rebuild
  scene.render();
  EXPECT_EQ(scene.mapper()->GetVolumeUploadCount(), 1);
  EXPECT_EQ(scene.mapper()->GetTableBuildCount(), 1);
  scene.mapper()->SetTransferFunction(transferFunctionPreset("bone"));
  scene.render();
  EXPECT_EQ(scene.mapper()->GetVolumeUploadCount(), 1);
  EXPECT_EQ(scene.mapper()->GetTableBuildCount(), 2);
  scene.image()->Modified();
  scene.render();
  EXPECT_EQ(scene.mapper()->GetVolumeUploadCount(), 2);
}

TEST(Hwrc, RefusesNonInt16InputWithoutCrashing) {
  const Volume v = phantom({16, 16, 16});
  HwrcScene scene(v, 32, 32);
  vtkNew<vtkImageData> floats;
  floats->SetDimensions(16, 16, 16);
  floats->AllocateScalars(VTK_FLOAT, 1);
  scene.mapper()->SetInputData(floats);
  const RgbaImage hw = scene.render();
  EXPECT_NE(scene.mapper()->GetLastError().find("VTK_SHORT"), std::string::npos);
  EXPECT_EQ(coverage(hw), 0.0);
}

TEST(Hwrc, BoundsAreTheWorldBoxOfVoxelCentres) {
  // The expected box, from the corners through the direction matrix by hand: it must be equal,
  // not merely contain the corners (an unrotated or padded box would contain them too).
  const Volume v = phantom({10, 20, 30}, {0.5, 1.0, 2.0}, obliqueDirection());
  vtkNew<vtkCardiacRaycastMapper> mapper;
  auto image = toVtkImage(v);
  mapper->SetInputData(image);
  const double* b = mapper->GetBounds();
  const Mat3 d = obliqueDirection();
  const Vec3 extent{9 * 0.5, 19 * 1.0, 29 * 2.0};
  for (int a = 0; a < 3; ++a) {
    double lo = v.geometry().origin[a], hi = lo;
    for (int c = 0; c < 3; ++c) {
      const double edge = d[a][c] * extent[c];
      (edge < 0 ? lo : hi) += edge;
    }
    EXPECT_NEAR(b[2 * a], lo, 1e-9) << "axis " << a;
    EXPECT_NEAR(b[2 * a + 1], hi, 1e-9) << "axis " << a;
  }
}

}  // namespace
}  // namespace cardio

namespace cardio {
namespace {

// Measurement, not a check (no timing thresholds in tests): run it with
// --gtest_also_run_disabled_tests --gtest_filter='*FrameTimes*'. Prints the median ms per frame
// of HWRC and vtkGPUVolumeRayCastMapper at the same step on a 192^3 volume at 800x800, and the
// sample rate of HWRC and of its fetch-only program.
double medianFrameMs(vtkRenderWindow* window) {
  for (int i = 0; i < 2; ++i) window->Render();
  std::vector<double> ms;
  for (int i = 0; i < 5; ++i) {
    const auto start = std::chrono::steady_clock::now();
    window->Render();
    window->WaitForCompletion();
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                     .count());
  }
  std::sort(ms.begin(), ms.end());
  return ms[2];
}

// Sample points of every pixel's ray without early termination: p0, the regular points, tExit.
double samplesPerFrame(const Volume& v, vtkCamera* camera, int w, int h, double stepVoxels) {
  const RayCamera rays = rayCamera(camera, w, h);
  const double stepMm = stepVoxels * std::min({v.spacing()[0], v.spacing()[1], v.spacing()[2]});
  double total = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const RayInterval span = RayCamera::clipToVolume(rays.pixelRay(x, y), v.geometry());
      if (!span.empty()) total += std::ceil((span.exit - span.enter) / stepMm) + 2;
    }
  return total;
}

TEST(Hwrc, DISABLED_FrameTimesOnThisGl) {
  const int w = 800, h = 800;
  const Volume v = phantom({192, 192, 192});
  HwrcScene scene(v, w, h, false);
  scene.mapper()->SetEarlyRayTermination(1.0);
  scene.mapper()->SetEmptySpaceSkipping(false);
  const double samples = samplesPerFrame(v, scene.camera(), w, h, 0.5);
  const double full = medianFrameMs(scene.window());
  scene.mapper()->SetFragmentShader("fetch_only.frag");
  const double fetch = medianFrameMs(scene.window());
  scene.mapper()->SetFragmentShader("raycast.frag");
  scene.mapper()->SetEarlyRayTermination(0.99);
  scene.mapper()->SetEmptySpaceSkipping(true);
  const double fast = medianFrameMs(scene.window());

  vtkNew<vtkGPUVolumeRayCastMapper> gpu;
  gpu->SetInputData(scene.image());
  gpu->AutoAdjustSampleDistancesOff();
  gpu->SetSampleDistance(0.5 * v.spacing()[0]);
  gpu->UseJitteringOff();
  vtkNew<vtkVolume> prop;
  prop->SetMapper(gpu);
  prop->SetProperty(makeVolumeProperty(cardiacTf()));
  scene.renderer()->RemoveAllViewProps();
  scene.renderer()->AddVolume(prop);
  const double vtkGpu = medianFrameMs(scene.window());

  std::cout << "[ hwrc ] 192^3 at 800x800, step 0.5, " << samples / 1e6
            << " M samples per frame (no early termination)\n"
            << "[ hwrc ] hwrc, no ERT, no skipping: " << full << " ms, " << samples / full / 1e3
            << " M samples/s\n"
            << "[ hwrc ] fetch-only program:        " << fetch << " ms, " << samples / fetch / 1e3
            << " M samples/s\n"
            << "[ hwrc ] hwrc, ERT 0.99 + skipping: " << fast << " ms\n"
            << "[ hwrc ] vtkGPUVolumeRayCastMapper:  " << vtkGpu << " ms\n";
}

}  // namespace
}  // namespace cardio
