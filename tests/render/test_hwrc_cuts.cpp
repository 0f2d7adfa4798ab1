// HWRC against SOFTRC where rays are cut: opaque geometry (depth), clipping planes and VTK's
// cropping regions, each checked against an independent expectation as well.
#include <gtest/gtest.h>

#include "render/HwrcTestScene.h"

namespace cardio {
namespace {

TEST(Hwrc, OpaqueCubeInsideTheVolumeCutsTheRays) {
  const Volume v = phantom({40, 40, 40});
  HwrcScene scene(v, 96, 96);
  const RgbaImage without = scene.render();
  vtkNew<vtkCubeSource> cube;
  const Vec3 c = v.geometry().voxelToWorld({20, 20, 20});
  cube->SetCenter(c.data());
  cube->SetXLength(12);
  cube->SetYLength(12);
  cube->SetZLength(12);
  vtkNew<vtkPolyDataMapper> cubeMapper;
  cubeMapper->SetInputConnection(cube->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(cubeMapper);
  actor->GetProperty()->SetColor(0.1, 0.9, 0.2);
  actor->GetProperty()->SetAmbient(1.0);
  actor->GetProperty()->SetDiffuse(0.0);
  scene.renderer()->AddActor(actor);
  const RgbaImage hw = scene.render();
  RaycastSettings s = settingsFor();
  s.depth = scene.depth();
  EXPECT_GT(maxDiff255(hw, without), 20.0);
  // What lies under the volume: the cube over the background, drawn alone.
  scene.renderer()->RemoveAllViewProps();
  scene.renderer()->AddActor(actor);
  const RgbaImage under = scene.render();
  // SOFTRC's C and A over a black background, put over that: pixel = C + (1 - A) * under.
  s.background = {0.0, 0.0, 0.0};
  s.stepVoxels = scene.mapper()->GetSampleStep();
  s.jitter = false;
  const RgbaImage raw =
      SoftwareRaycaster(v, cardiacTf()).render(rayCamera(scene.camera(), 96, 96), s);
  RgbaImage sw = raw;
  for (std::size_t p = 0; p < raw.pixelCount(); ++p)
    for (int ch = 0; ch < 3; ++ch)
      sw.rgba()[4 * p + ch] =
          raw.rgba()[4 * p + ch] + (1 - raw.rgba()[4 * p + 3]) * under.rgba()[4 * p + ch];
  const double rmse = rmse255(hw, sw);
  EXPECT_LE(rmse, 0.5) << "max " << maxDiff255(hw, sw);
  std::cout << "[ hwrc ] opaque cube: RMSE " << rmse << "/255, max " << maxDiff255(hw, sw)
            << "/255\n";
}

TEST(Hwrc, ClippingPlaneHalvesTheImage) {
  const Volume v = phantom({40, 40, 40});
  HwrcScene scene(v, 96, 96);
  const Vec3 c = v.geometry().voxelToWorld({20, 20, 20});
  vtkCamera* camera = scene.camera();
  camera->SetFocalPoint(c.data());
  camera->SetPosition(c[0], c[1] - 150, c[2]);
  camera->SetViewUp(0, 0, 1);
  scene.renderer()->ResetCameraClippingRange();
  const RgbaImage full = scene.render();
  // Keep x >= centre: seen from -y with z up, +x is the image's right half.
  vtkNew<vtkPlane> plane;
  plane->SetOrigin(c.data());
  plane->SetNormal(1, 0, 0);
  vtkNew<vtkPlaneCollection> planes;
  planes->AddItem(plane);
  scene.mapper()->SetClippingPlanes(planes);
  const RgbaImage clipped = scene.render();
  double leftMax = 0, rightDiff = 0;
  for (int y = 0; y < 96; ++y)
    for (int x = 0; x < 96; ++x)
      for (int ch = 0; ch < 3; ++ch) {
        const double d =
            255.0 * std::abs(clipped.pixel(x, y)[ch] - static_cast<float>(kBackground[ch]));
        if (x < 47) leftMax = std::max(leftMax, d);
        if (x > 49)
          rightDiff =
              std::max(rightDiff, 255.0 * std::abs(clipped.pixel(x, y)[ch] - full.pixel(x, y)[ch]));
      }
  EXPECT_EQ(leftMax, 0.0) << "the clipped half must show only the background";
  // The kept half is the unclipped image: every ray there runs at x >= centre (the camera sits
  // on the plane), so a plane applied with the wrong sign, offset or to the kept side fails here.
  EXPECT_LT(rightDiff, 1e-3) << "the kept half must be the unclipped image";
  EXPECT_GT(coverage(full), 0.08);
  EXPECT_GT(coverage(clipped), 0.03);
  EXPECT_LT(coverage(clipped), coverage(full) * 0.75);
  std::cout << "[ hwrc ] clipping: right half max change " << rightDiff << "/255\n";
}

TEST(Hwrc, CroppingBoxRendersLikeTheCroppedVolume) {
  const Volume v = phantom({40, 40, 40}, {0.8, 1.0, 1.3});
  HwrcScene scene(v, 96, 96);
  const int lo[3] = {5, 8, 3}, hi[3] = {30, 35, 33};
  // vtkVolumeMapper's planes are in volume coordinates: origin + spacing * index.
  double planes[6];
  VolumeGeometry cropped = v.geometry();
  for (int a = 0; a < 3; ++a) {
    planes[2 * a] = v.geometry().origin[a] + v.spacing()[a] * lo[a];
    planes[2 * a + 1] = v.geometry().origin[a] + v.spacing()[a] * hi[a];
    cropped.dimensions[a] = hi[a] - lo[a] + 1;
    cropped.origin[a] = planes[2 * a];
  }
  scene.mapper()->CroppingOn();
  scene.mapper()->SetCroppingRegionPlanes(planes);
  scene.mapper()->SetCroppingRegionFlagsToSubVolume();
  const RgbaImage hw = scene.render();
  Volume sub(cropped);
  for (int k = 0; k < cropped.dimensions[2]; ++k)
    for (int j = 0; j < cropped.dimensions[1]; ++j)
      for (int i = 0; i < cropped.dimensions[0]; ++i)
        sub.at(i, j, k) = v.at(i + lo[0], j + lo[1], k + lo[2]);
  const RgbaImage sw = scene.softrc(sub, cardiacTf(), settingsFor());
  EXPECT_GT(coverage(sw), 0.05);
  EXPECT_LE(footprintRmse(hw, sw), kAgreementRmse) << "max " << maxDiff255(hw, sw);
  std::cout << "[ hwrc ] cropping: footprint RMSE " << footprintRmse(hw, sw) << "/255, max "
            << maxDiff255(hw, sw) << "/255\n";
}

// The planes are in data coordinates (origin + direction * spacing * index): on a volume whose
// x and y axes run backwards (direction diag(-1, -1, 1), as LPS readers write), the data box
// [x0, x1] x [y0, y1] x [z0, z1] holds voxels (n - 1 - i) of the forward indices. Reading the
// planes as origin + spacing * index (the old code) put the box outside the volume: nothing drew.
TEST(Hwrc, CroppingPlanesAreDataCoordinatesOfAFlippedVolume) {
  VolumeGeometry flipped = phantom({40, 40, 40}).geometry();
  flipped.direction = {{{-1, 0, 0}, {0, -1, 0}, {0, 0, 1}}};
  Volume v(flipped);
  const Volume forward = phantom({40, 40, 40});
  for (int k = 0; k < 40; ++k)
    for (int j = 0; j < 40; ++j)
      for (int i = 0; i < 40; ++i) v.at(i, j, k) = forward.at(i, j, k);
  HwrcScene scene(v, 96, 96);
  const int lo[3] = {5, 8, 3}, hi[3] = {30, 35, 33};
  const Vec3 a = flipped.voxelToWorld({double(lo[0]), double(lo[1]), double(lo[2])});
  const Vec3 b = flipped.voxelToWorld({double(hi[0]), double(hi[1]), double(hi[2])});
  const double planes[6] = {a[0], b[0], a[1], b[1], a[2], b[2]};
  scene.mapper()->CroppingOn();
  scene.mapper()->SetCroppingRegionPlanes(planes);
  const RgbaImage hw = scene.render();
  VolumeGeometry cropped = flipped;
  for (int ax = 0; ax < 3; ++ax) cropped.dimensions[ax] = hi[ax] - lo[ax] + 1;
  cropped.origin = a;
  Volume sub(cropped);
  for (int k = 0; k < cropped.dimensions[2]; ++k)
    for (int j = 0; j < cropped.dimensions[1]; ++j)
      for (int i = 0; i < cropped.dimensions[0]; ++i)
        sub.at(i, j, k) = v.at(i + lo[0], j + lo[1], k + lo[2]);
  const RgbaImage sw = scene.softrc(sub, cardiacTf(), settingsFor());
  EXPECT_GT(coverage(sw), 0.05);
  EXPECT_LE(footprintRmse(hw, sw), kAgreementRmse) << "max " << maxDiff255(hw, sw);
}

// Every region flag VTK defines, on an oblique volume (the planes cut it at an angle), against
// SOFTRC given the same cropping. Before the flags were honoured, fence and cross rendered as the
// subvolume and the planes ignored the direction matrix: both fail here by 10-100/255.
TEST(Hwrc, CroppingRegionFlagsOnAnObliqueVolumeMatchSoftrc) {
  const Volume v = phantom({40, 36, 32}, {1.0, 1.1, 1.2}, obliqueDirection());
  HwrcScene scene(v, 96, 96);
  const double* bounds = scene.mapper()->GetBounds();
  std::array<double, 6> planes;
  for (int a = 0; a < 3; ++a) {
    const double centre = 0.5 * (bounds[2 * a] + bounds[2 * a + 1]);
    const double half = 0.15 * (bounds[2 * a + 1] - bounds[2 * a]);
    planes[2 * a] = centre + half;  // either order is allowed
    planes[2 * a + 1] = centre - half;
  }
  const RgbaImage full = scene.render();
  scene.mapper()->CroppingOn();
  scene.mapper()->SetCroppingRegionPlanes(planes.data());
  std::vector<RgbaImage> images;
  for (int flags : {CroppingRegions::kSubVolume, CroppingRegions::kFence,
                    CroppingRegions::kInvertedFence, CroppingRegions::kCross,
                    CroppingRegions::kInvertedCross, (1 << 0) | (1 << 4) | (1 << 14) | (1 << 26)}) {
    SCOPED_TRACE(flags);
    scene.mapper()->SetCroppingRegionFlags(flags);
    RaycastSettings cropped;
    cropped.cropping.emplace(planes, flags);
    expectAgreement(scene, v, cardiacTf(), BlendMode::Composite, 0.01, cropped);
    images.push_back(scene.render());
    EXPECT_GT(maxDiff255(images.back(), full), 20.0) << "the cropping must remove something";
  }
  for (std::size_t i = 1; i < images.size(); ++i)
    EXPECT_GT(maxDiff255(images[i], images[0]), 20.0) << "flags " << i << " drew the subvolume";
  // MIP over the kept pieces only.
  scene.mapper()->SetCroppingRegionFlagsToFence();
  scene.mapper()->SetBlendModeToMaximumIntensity();
  RaycastSettings fence;
  fence.cropping.emplace(planes, CroppingRegions::kFence);
  expectAgreement(scene, v, cardiacTf(), BlendMode::Mip, 0.02, fence);
}

// VTK's own mappers take 6 clipping planes; HWRC takes 16 and refuses more by name.
TEST(Hwrc, UsesSixteenClippingPlanesAndRefusesMore) {
  const Volume v = phantom({40, 40, 40});
  HwrcScene scene(v, 96, 96);
  const Vec3 c = v.geometry().voxelToWorld({20, 20, 20});
  auto plane = [&](double nx, double ny, double nz, double offset) {
    vtkNew<vtkPlane> p;
    p->SetOrigin(c[0] + offset * nx, c[1] + offset * ny, c[2] + offset * nz);
    p->SetNormal(nx, ny, nz);
    return vtkSmartPointer<vtkPlane>(p.GetPointer());
  };
  // Two planes that cut (x >= centre, y <= centre + 5), alone and as the last two of 16.
  vtkNew<vtkPlaneCollection> cutting, sixteen;
  cutting->AddItem(plane(1, 0, 0, 0));
  cutting->AddItem(plane(0, -1, 0, -5));
  for (int i = 0; i < 14; ++i) sixteen->AddItem(plane(0, 0, 1, -200.0 - i));  // keep everything
  sixteen->AddItem(plane(1, 0, 0, 0));
  sixteen->AddItem(plane(0, -1, 0, -5));
  scene.mapper()->SetClippingPlanes(cutting);
  const RgbaImage two = scene.render();
  scene.mapper()->SetClippingPlanes(sixteen);
  const RgbaImage all = scene.render();
  ASSERT_TRUE(scene.mapper()->GetLastError().empty()) << scene.mapper()->GetLastError();
  scene.mapper()->SetClippingPlanes(static_cast<vtkPlaneCollection*>(nullptr));
  const RgbaImage none = scene.render();
  EXPECT_GT(maxDiff255(none, two), 20.0);
  EXPECT_LT(maxDiff255(all, two), 1e-3) << "planes 15 and 16 must cut like planes 1 and 2";
  sixteen->AddItem(plane(0, 1, 0, -300));
  scene.mapper()->SetClippingPlanes(sixteen);
  const RgbaImage refused = scene.render();
  EXPECT_NE(scene.mapper()->GetLastError().find("17 clipping planes given, at most 16"),
            std::string::npos)
      << scene.mapper()->GetLastError();
  EXPECT_EQ(coverage(refused), 0.0);
}

}  // namespace
}  // namespace cardio
