// HWRC's Phong shading: gradients in world space, checked on flat faces and against an analytic
// Lambertian sphere.
#include <gtest/gtest.h>

#include "render/HwrcTestScene.h"

namespace cardio {
namespace {

// A flat tissue face (k >= 16) in air, a white transfer function and the property's default
// lighting (0.1 + 0.7 + 0.2 = 1): seen face-on the headlight gives exactly the unshaded colour,
// seen at 60 degrees clearly less.
TEST(Hwrc, ShadingLeavesAFaceOnSurfaceAndDarkensAnObliqueOne) {
  VolumeGeometry g;
  g.dimensions = {32, 32, 32};
  Volume v(g);
  for (int k = 16; k < 32; ++k)
    for (int j = 0; j < 32; ++j)
      for (int i = 0; i < 32; ++i) v.at(i, j, k) = 300;
  HwrcScene scene(v, 64, 64);
  TransferFunction tf;
  tf.addOpacity(-1024, 0.0);
  tf.addOpacity(0, 0.0);
  tf.addOpacity(300, 0.3);
  tf.addColor(-1024, {1.0, 1.0, 1.0});
  scene.mapper()->SetTransferFunction(tf);
  vtkCamera* camera = scene.camera();
  camera->ParallelProjectionOn();
  camera->SetParallelScale(12.0);
  camera->SetFocalPoint(15.5, 15.5, 16.0);
  camera->SetPosition(15.5, 15.5, -100.0);
  camera->SetViewUp(0, 1, 0);
  camera->SetClippingRange(1.0, 300.0);
  auto render = [&](bool shading) {
    scene.mapper()->SetShading(shading);
    return scene.render();
  };
  const RgbaImage flat = render(false), lit = render(true);
  EXPECT_TRUE(allFinite(lit));
  EXPECT_GT(coverage(flat), 0.5);
  EXPECT_LT(maxDiff255(flat, lit), 0.05);
  camera->Elevation(60.0);
  camera->OrthogonalizeViewUp();
  const RgbaImage obliqueFlat = render(false), obliqueLit = render(true);
  // The volume's own red, C = pixel - (1 - A) * background, summed over the image.
  auto volumeRed = [](const RgbaImage& image) {
    double sum = 0;
    for (std::size_t p = 0; p < image.pixelCount(); ++p)
      sum += image.rgba()[4 * p] - (1 - image.rgba()[4 * p + 3]) * kBackground[0];
    return sum;
  };
  const double sumFlat = volumeRed(obliqueFlat), sumLit = volumeRed(obliqueLit);
  EXPECT_GT(sumFlat, 0.0);
  EXPECT_LT(sumLit, 0.8 * sumFlat);
}

// Against an analytic Lambertian sphere (SOFTRC has no shading): a radial HU field around a
// world-space centre on an anisotropic, oblique grid, an opaque shell at HU 300, a white transfer
// function and pure diffuse light (ambient 0, diffuse 1, specular 0). The headlight makes a pixel
// whose ray passes at distance rho from the centre |cos| = sqrt(1 - rho^2 / r^2) bright, r the
// radius where the light is emitted. Catches
// an unshaded image (1 everywhere), normals taken in index space without the spacing and
// direction (the oblique grid tilts them), a one-sided or unnormalised normal.
TEST(Hwrc, ShadingMatchesAnAnalyticLambertianSphere) {
  VolumeGeometry g;
  g.dimensions = {48, 40, 36};
  g.spacing = {0.8, 1.0, 1.25};
  g.direction = obliqueDirection();
  g.origin = {-10.0, 5.0, 20.0};
  Volume v(g);
  const Vec3 centre = g.voxelToWorld({23.5, 19.5, 17.5});
  const double radius = 14.0;
  for (int k = 0; k < 36; ++k)
    for (int j = 0; j < 40; ++j)
      for (int i = 0; i < 48; ++i) {
        const Vec3 p = g.voxelToWorld({double(i), double(j), double(k)});
        const double r = std::sqrt((p[0] - centre[0]) * (p[0] - centre[0]) +
                                   (p[1] - centre[1]) * (p[1] - centre[1]) +
                                   (p[2] - centre[2]) * (p[2] - centre[2]));
        v.at(i, j, k) =
            static_cast<int16_t>(std::clamp(300.0 + 100.0 * (radius - r), -1000.0, 1000.0));
      }
  constexpr int kSize = 96;
  HwrcScene scene(v, kSize, kSize);
  TransferFunction tf;
  tf.addOpacity(-1024, 0.0);
  tf.addOpacity(250, 0.0);
  tf.addOpacity(350, 0.999);
  tf.addColor(-1024, {1.0, 1.0, 1.0});
  scene.mapper()->SetTransferFunction(tf);
  scene.mapper()->SetEmptySpaceSkipping(false);
  vtkVolumeProperty* property = scene.prop()->GetProperty();
  property->SetAmbient(0.0);
  property->SetDiffuse(1.0);
  property->SetSpecular(0.0);
  vtkCamera* camera = scene.camera();
  camera->ParallelProjectionOn();
  camera->SetParallelScale(1.2 * radius);
  camera->SetFocalPoint(centre.data());
  camera->SetPosition(centre[0] + 30.0, centre[1] - 80.0, centre[2] + 40.0);
  camera->SetViewUp(0, 0, 1);
  camera->SetClippingRange(1.0, 300.0);
  const RayCamera rays = rayCamera(camera, kSize, kSize);
  auto errorAgainstLambert = [&](const RgbaImage& image, int& checked) {
    double worst = 0.0;
    checked = 0;
    for (int py = 0; py < kSize; ++py)
      for (int px = 0; px < kSize; ++px) {
        const Ray ray = rays.pixelRay(px, py);
        Vec3 toCentre{centre[0] - ray.origin[0], centre[1] - ray.origin[1],
                      centre[2] - ray.origin[2]};
        const double along = toCentre[0] * ray.direction[0] + toCentre[1] * ray.direction[1] +
                             toCentre[2] * ray.direction[2];
        double rho2 = 0;
        for (int a = 0; a < 3; ++a) rho2 += std::pow(toCentre[a] - along * ray.direction[a], 2);
        if (rho2 > std::pow(0.85 * radius, 2)) continue;  // the rim: grazing rays
        const float* p = image.pixel(px, py);
        const double alpha = p[3];
        if (alpha < 0.99) {
          ADD_FAILURE() << "pixel " << px << "," << py << " is not opaque: " << alpha;
          return 1.0;
        }
        // The light comes from the shell r in [R - 0.5, R + 0.5] (HU 350 to 250) where the
        // opacity rises: a weighted mean of |cos| over it lies between its two ends' values.
        const double lambertInner = std::sqrt(1.0 - rho2 / std::pow(radius - 0.5, 2));
        const double lambertOuter = std::sqrt(1.0 - rho2 / std::pow(radius + 0.5, 2));
        for (int ch = 0; ch < 3; ++ch) {
          const double colour = (p[ch] - (1.0 - alpha) * kBackground[ch]) / alpha;
          worst = std::max({worst, lambertInner - colour, colour - lambertOuter});
        }
        ++checked;
      }
    return worst;
  };
  int checked = 0;
  scene.mapper()->SetShading(true);
  const double lit = errorAgainstLambert(scene.render(), checked);
  ASSERT_TRUE(scene.mapper()->GetLastError().empty()) << scene.mapper()->GetLastError();
  EXPECT_GT(checked, 1500);
  scene.mapper()->SetShading(false);
  const double flat = errorAgainstLambert(scene.render(), checked);
  std::cout << "[ hwrc ] Lambertian sphere: largest step outside the shell's |cos| range " << lit
            << " over " << checked << " pixels (unshaded: " << flat << ")\n";
  EXPECT_LT(lit, 0.01);
  EXPECT_GT(flat, 0.3) << "the unshaded image must fail the same check";
}

}  // namespace
}  // namespace cardio
