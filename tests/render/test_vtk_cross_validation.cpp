// VTK's own volume mappers against our reference on the same volume, transfer function
// (makeVolumeProperty), camera (CameraSetup) and background; and the `render` / `compare`
// commands end to end. Needs an X display (Xvfb): VTK renders off screen through GLX.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <vtkColorTransferFunction.h>
#include <vtkPiecewiseFunction.h>
#include <vtkVolumeProperty.h>

#include "core/ImageError.h"
#include "io/export/ImageFile.h"
#include "render/OffscreenRender.h"
#include "render/VtkVolumeProperty.h"
#include "io/PresetLibrary.h"

using namespace cardio;

namespace {

// A smooth blob: Gaussian HU profile, so that every renderer samples a band-limited signal and
// the differences left are those of the optics, not of aliasing.
Volume smoothVolume() {
  VolumeGeometry g;
  g.dimensions = {40, 36, 32};
  g.spacing = {1.0, 1.1, 1.2};
  g.origin = {-20, -18, -16};
  Volume v(g);
  for (int k = 0; k < 32; ++k)
    for (int j = 0; j < 36; ++j)
      for (int i = 0; i < 40; ++i) {
        const Vec3 p = g.voxelToWorld({double(i), double(j), double(k)});
        const double r2 =
            (p[0] + 2) * (p[0] + 2) / 200 + p[1] * p[1] / 160 + (p[2] - 1) * (p[2] - 1) / 130;
        v.at(i, j, k) = int16_t(std::lround(-1000 + 2000 * std::exp(-r2)));
      }
  return v;
}

TransferFunction smoothTf() {
  TransferFunction tf;
  tf.addOpacity(-1024, 0.0);
  tf.addOpacity(-200, 0.0);
  tf.addOpacity(600, 0.15);
  tf.addOpacity(1000, 0.3);
  tf.addColor(-1024, {0.2, 0.1, 0.05});
  tf.addColor(0, {0.9, 0.4, 0.2});
  tf.addColor(1000, {1.0, 0.95, 0.8});
  return tf;
}

RenderRequest request(const std::string& mapper, double step) {
  RenderRequest r;
  r.mapper = mapper;
  r.step = step;
  r.width = r.height = 128;
  r.background = {0.1, 0.15, 0.2};
  r.earlyTermination = 1.0;
  r.jitter = false;
  r.view.zoom = 1.6;
  return r;
}

// Fraction of colour values that sit on the 8-bit grid k / 255.
double eightBitFraction(const RgbaImage& image) {
  std::size_t on = 0, all = 0;
  for (std::size_t p = 0; p < image.pixelCount(); ++p)
    for (int c = 0; c < 3; ++c) {
      const double v = 255.0 * image.rgba()[4 * p + c];
      on += std::abs(v - std::round(v)) < 1e-3;
      ++all;
    }
  return double(on) / all;
}

struct CliRun {
  int status;
  std::string out;
};

CliRun runCli(const std::string& args) {
  const std::string log = testing::TempDir() + "cardio4d_cli.log";
  const int raw =
      std::system((std::string(CARDIO4D_BINARY) + " " + args + " >" + log + " 2>&1").c_str());
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  return {WEXITSTATUS(raw), text.str()};
}

}  // namespace

TEST(VtkVolumeProperty, CarriesTheTransferFunctionNodes) {
  for (const std::string& name : transferFunctionPresetNames()) {
    const TransferFunction tf = transferFunctionPreset(name);
    const auto property = makeVolumeProperty(tf);
    EXPECT_DOUBLE_EQ(property->GetScalarOpacityUnitDistance(), tf.unitDistanceMm());
    EXPECT_EQ(property->GetShade(), 0);
    vtkPiecewiseFunction* opacity = property->GetScalarOpacity();
    vtkColorTransferFunction* colour = property->GetRGBTransferFunction();
    EXPECT_LT(opacity->GetSize(), 20) << name;  // the nodes, not a dense sampling
    for (double hu = -1500; hu <= 3500; hu += 3.7) {
      ASSERT_NEAR(opacity->GetValue(hu), tf.opacity(hu), 1e-9) << name << " " << hu;
      double rgb[3];
      colour->GetColor(hu, rgb);
      for (int c = 0; c < 3; ++c) ASSERT_NEAR(rgb[c], tf.color(hu)[c], 1e-6) << name << " " << hu;
    }
  }
}

TEST(VtkCrossValidation, GpuMapperConvergesToTheReference) {
  const Volume v = smoothVolume();
  const TransferFunction tf = smoothTf();
  const RgbaImage ref = renderImage(v, tf, request("reference", 0.5));
  const RgbaImage gpu = renderImage(v, tf, request("vtk-gpu", 0.1));
  const ImageError e = ImageError::footprint(ref, gpu);
  std::printf(
      "vtk-gpu (step 0.1) vs reference: rmse %.3f max %.2f psnr %.1f dB over %zu px; "
      "%.0f%% of values on the 8-bit grid\n",
      e.rmse, e.maxAbs, e.psnr, e.pixels, 100 * eightBitFraction(gpu));
  // How much of that is the 8-bit framebuffer alone: the reference rounded the same way.
  RgbaImage rounded = ref;
  for (float& c : rounded.rgba()) c = std::round(255.0f * c) / 255.0f;
  std::printf("reference rounded to 8 bit vs reference: rmse %.3f\n",
              ImageError::footprint(ref, rounded).rmse);
  EXPECT_GT(e.pixels, 3000u);
  // What is left: VTK reads the framebuffer back as floats but draws into RGBA8 (rounding:
  // 0.29 RMSE by itself), and opacity-corrects point samples where we pre-integrate segments.
  EXPECT_LT(e.rmse, 0.8);    // measured 0.45
  EXPECT_LT(e.maxAbs, 4.0);  // measured 1.35
  // At its default-like step the GPU mapper is still close.
  EXPECT_LT(ImageError::footprint(ref, renderImage(v, tf, request("vtk-gpu", 1.0))).rmse, 3.0);
}

TEST(VtkCrossValidation, FixedPointMapperIsCloseToTheReference) {
  const Volume v = smoothVolume();
  const TransferFunction tf = smoothTf();
  const RgbaImage ref = renderImage(v, tf, request("reference", 0.5));
  const RgbaImage cpu = renderImage(v, tf, request("vtk-cpu", 0.25));
  const ImageError e = ImageError::footprint(ref, cpu);
  std::printf("vtk-cpu (step 0.25) vs reference: rmse %.3f max %.2f over %zu px\n", e.rmse,
              e.maxAbs, e.pixels);
  EXPECT_GT(e.pixels, 3000u);
  EXPECT_LT(e.rmse, 4.0);  // measured 2.0
}

TEST(VtkCrossValidation, SoftrcAgreesWithTheReferenceThroughTheDispatch) {
  const Volume v = smoothVolume();
  const TransferFunction tf = smoothTf();
  const RgbaImage ref = renderImage(v, tf, request("reference", 0.5));
  const ImageError e = ImageError::footprint(ref, renderImage(v, tf, request("softrc", 0.5)));
  EXPECT_LT(e.rmse, 0.1);
  EXPECT_THROW(renderImage(v, tf, request("no-such-mapper", 0.5)), std::invalid_argument);
  RenderRequest bad = request("softrc", -1);
  EXPECT_THROW(renderImage(v, tf, bad), std::invalid_argument);
}

TEST(ImageFile, ExrRoundTripIsExactAndPngIsEightBit) {
  RgbaImage image(7, 5, true);
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 7; ++x) {
      float* p = image.pixel(x, y);
      p[0] = 0.1234567f * x, p[1] = 1.0f / (y + 3), p[2] = 1e-7f * x * y, p[3] = 0.5f + 0.01f * y;
      image.depth(x, y) = 0.25f + 0.001f * (x + 7 * y);
    }
  const std::string dir = testing::TempDir();
  writeImage(image, dir + "roundtrip.exr");
  const RgbaImage back = readImage(dir + "roundtrip.exr");
  ASSERT_TRUE(back.sameSize(image));
  ASSERT_TRUE(back.hasDepth());
  EXPECT_EQ(back.rgba(), image.rgba());  // float channels: bit-exact
  EXPECT_EQ(back.depthPlane(), image.depthPlane());
  writeImage(image, dir + "roundtrip.png");
  const RgbaImage png = readImage(dir + "roundtrip.png");
  ASSERT_TRUE(png.sameSize(image));
  EXPECT_NEAR(png.pixel(6, 0)[0], std::round(255 * 0.1234567f * 6) / 255, 1e-6);  // row order kept
  EXPECT_NEAR(png.pixel(0, 4)[1], std::round(255.0f / 7) / 255, 1e-6);
  EXPECT_THROW(writeImage(image, dir + "image.tiff"), std::invalid_argument);
  EXPECT_THROW(readImage(dir + "missing.exr"), std::invalid_argument);
  std::ofstream(dir + "garbage.exr") << "not an exr";
  EXPECT_THROW(readImage(dir + "garbage.exr"), std::invalid_argument);
}

TEST(RenderCommand, RendersComparesAndRejectsBadInput) {
  const std::string dir = testing::TempDir();
  const std::string input = "phantom:size=40,phases=2";
  CliRun r =
      runCli("render " + input + " --phase 1 --size 64x48 --step 1 --out " + dir + "a.exr --json");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("\"mapper\":\"softrc\""), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"size\":\"64x48\""), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"ms\""), std::string::npos) << r.out;
  r = runCli("render " + input + " --phase 1 --size 64x48 --mapper reference --out " + dir +
             "b.exr");
  ASSERT_EQ(r.status, 0) << r.out;
  r = runCli("compare " + dir + "b.exr " + dir + "a.exr --json");
  ASSERT_EQ(r.status, 0) << r.out;
  for (const char* key : {"\"rmse\"", "\"max_err\"", "\"psnr\"", "\"pixels\""})
    EXPECT_NE(r.out.find(key), std::string::npos) << r.out;
  const ImageError e = ImageError::footprint(readImage(dir + "b.exr"), readImage(dir + "a.exr"));
  EXPECT_NE(r.out.find(std::to_string(e.pixels)), std::string::npos) << r.out;
  r = runCli("compare " + dir + "a.exr " + dir + "a.exr --json");
  EXPECT_NE(r.out.find("\"rmse\":0.0"), std::string::npos) << r.out;

  EXPECT_EQ(runCli("render " + input + " --mapper warp --out " + dir + "x.exr").status, 2);
  EXPECT_EQ(runCli("render " + input + " --size 64 --out " + dir + "x.exr").status, 2);
  EXPECT_EQ(runCli("render " + input + " --size 0x10 --out " + dir + "x.exr").status, 2);
  EXPECT_EQ(runCli("render " + input + " --phase 5 --out " + dir + "x.exr").status, 2);
  EXPECT_EQ(runCli("render " + input + " --blend sum --out " + dir + "x.exr").status, 2);
  EXPECT_EQ(runCli("render " + input + " --out " + dir + "x.bmp").status, 2);
  EXPECT_EQ(runCli("render " + input).status, 2);  // no --out
  EXPECT_EQ(runCli("render /no/such/volume.mha --out " + dir + "x.exr").status, 2);
  r = runCli("render " + input + " --size 32x32 --step 2 --out " + dir + "small.exr");
  ASSERT_EQ(r.status, 0) << r.out;
  r = runCli("compare " + dir + "a.exr " + dir + "small.exr");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("sizes differ"), std::string::npos) << r.out;
  EXPECT_EQ(runCli("compare " + dir + "a.exr " + dir + "none.exr").status, 2);
}
