// EXACT against emission-absorption integrals in closed form. Every expected value below is
// computed here from the geometry and the TF by formula, with none of ExactRaycaster's code
// (no cell walk, no cubic, no quadrature). Tolerance: 1e-6 relative (+1e-9 absolute for values
// near zero) on opacity and premultiplied colour, the adaptive rule's own bound per piece.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>
#include <stdexcept>

#include "core/raycast/ExactRaycaster.h"
#include "support/ShippedPreset.h"

using namespace cardio;

namespace {

constexpr double kRelTol = 1e-6, kAbsTol = 1e-9;
const Rgb kColour{0.9, 0.5, 0.2};

void expectClose(double value, double expected, const std::string& what) {
  EXPECT_NEAR(value, expected, kRelTol * std::abs(expected) + kAbsTol) << what;
}

// Colour kColour everywhere; opacity `alpha` per unit distance at and below `edge` HU, falling
// to zero 1e-7 HU above it (a step the exact raycaster must cut at, not sample across).
TransferFunction stepBelow(double edge, double alpha, double unit = 1.0) {
  TransferFunction tf(unit);
  tf.addOpacity(-1024, alpha);
  tf.addOpacity(edge, alpha);
  tf.addOpacity(edge + 1e-7, 0.0);
  tf.addOpacity(3071, 0.0);
  tf.addColor(0, kColour);
  return tf;
}

Vec3 normalised(Vec3 d) {
  const double n = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  return {d[0] / n, d[1] / n, d[2] / n};
}

// Rotation about z by `angle` (radians): a direction matrix that is not the identity.
Mat3 rotationZ(double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return Mat3{{{c, -s, 0}, {s, c, 0}, {0, 0, 1}}};
}

void expectAbsorbing(const ExactRadiance& r, double depth, const Rgb& colour,
                     const std::string& what) {
  ASSERT_TRUE(r.hit) << what;
  const double alpha = -std::expm1(-depth);
  expectClose(r.alpha, alpha, what + " alpha");
  for (int ch = 0; ch < 3; ++ch) expectClose(r.colour[ch], colour[ch] * alpha, what + " colour");
}

// The trilinear interpolant of HU = |ijk - centre|^2 (integer centre): along each axis the
// linear interpolation of x^2 between integers, i^2 + (2i + 1)(x - i), summed over the axes.
double interpolatedSquare(const Vec3& ijk, const Vec3& centre) {
  double sum = 0;
  for (int a = 0; a < 3; ++a) {
    const double x = ijk[a] - centre[a], i = std::floor(x);
    sum += i * i + (2 * i + 1) * (x - i);
  }
  return sum;
}

// Where the convex function g(t) first drops to `level` and last rises past it, by bisection
// from its minimum (found by golden-section search) — assumes min g < level.
std::pair<double, double> levelCrossings(const std::function<double(double)>& g, double t0,
                                         double t1, double level) {
  double lo = t0, hi = t1;
  for (int i = 0; i < 200; ++i) {
    const double a = lo + (hi - lo) / 3, b = hi - (hi - lo) / 3;
    (g(a) < g(b) ? hi : lo) = (g(a) < g(b) ? b : a);
  }
  const double tMin = 0.5 * (lo + hi);
  auto bisect = [&](double outside, double inside) {
    for (int i = 0; i < 200; ++i) {
      const double mid = 0.5 * (outside + inside);
      (g(mid) > level ? outside : inside) = mid;
    }
    return 0.5 * (outside + inside);
  };
  return {bisect(t0, tMin), bisect(t1, tMin)};
}

}  // namespace

TEST(ExactRaycaster, ConstantBoxMatchesTheClosedForm) {
  // A homogeneous box, oblique and anisotropic: alpha = 1 - exp(-tau L) with L the chord, which
  // for a ray through the centre along unit d (in the box's own axes) is 2 min_a h_a / |d_a|.
  VolumeGeometry g;
  g.dimensions = {9, 7, 12};
  g.spacing = {1.3, 0.7, 1.1};
  g.origin = {-4.0, 2.0, 5.0};
  g.direction = rotationZ(0.4);
  const Volume box(g, 400);
  const double alpha = 0.15, unit = 2.0;
  const TransferFunction tf = stepBelow(1000, alpha, unit);
  const double tau = -std::log1p(-alpha) / unit;
  const ExactRaycaster exact(box, tf);
  const Vec3 centre = g.voxelToWorld({4.0, 3.0, 5.5});
  const double half[3] = {4 * 1.3, 3 * 0.7, 5.5 * 1.1};
  std::mt19937 rng(7);
  std::normal_distribution<double> n(0, 1);
  for (int trial = 0; trial < 50; ++trial) {
    const Vec3 d = normalised({n(rng), n(rng), n(rng)});
    double chord = 1e300;
    for (int a = 0; a < 3; ++a) {
      double local = 0;  // d in the box's own axes: the direction matrix transposed
      for (int r = 0; r < 3; ++r) local += g.direction[r][a] * d[r];
      if (local != 0) chord = std::min(chord, 2 * half[a] / std::abs(local));
    }
    const Vec3 origin{centre[0] - 50 * d[0], centre[1] - 50 * d[1], centre[2] - 50 * d[2]};
    expectAbsorbing(exact.integrate(origin, d, {}), tau * chord, kColour,
                    "trial " + std::to_string(trial));
  }
  // A ray that starts inside (the near plane cuts the box) integrates from t = 0 on, and one
  // that passes beside the box meets nothing.
  const Vec3 x = normalised({g.direction[0][0], g.direction[1][0], g.direction[2][0]});
  expectAbsorbing(exact.integrate(centre, x, {}), tau * half[0], kColour, "from the centre");
  const Vec3 beside{centre[0], centre[1], centre[2] + 10.0};
  EXPECT_FALSE(exact.integrate(beside, x, {}).hit);
}

TEST(ExactRaycaster, SingleSliceIsASlabOneSpacingThick) {
  // A 6 x 5 x 1 volume (one CT slice, 2.5 mm thick): a ray at angle theta to the slice normal
  // crosses 2.5 / |cos theta| mm of it, so alpha = 1 - exp(-tau 2.5 / |cos theta|).
  VolumeGeometry g;
  g.dimensions = {6, 5, 1};
  g.spacing = {0.8, 0.8, 2.5};
  g.origin = {-2.0, -1.6, 10.0};
  const Volume slice(g, 300);
  const double alpha = 0.2;
  const TransferFunction tf = stepBelow(1000, alpha);
  const double tau = -std::log1p(-alpha);
  const ExactRaycaster exact(slice, tf);
  for (double theta : {0.0, 0.3, 0.7}) {
    const Vec3 d{std::sin(theta), 0.0, std::cos(theta)};
    const Vec3 centre = g.voxelToWorld({2.5, 2.0, 0.0});
    const Vec3 origin{centre[0] - 20 * d[0], centre[1], centre[2] - 20 * d[2]};
    expectAbsorbing(exact.integrate(origin, d, {}), tau * 2.5 / std::cos(theta), kColour,
                    "theta " + std::to_string(theta));
  }
}

TEST(ExactRaycaster, RenderMapsPixelsAndCompositesTheBackground) {
  // Orthographic camera looking down -z over x, y in [-8, 8] (inverse projection: NDC ->
  // world (8x, 8y, 20 - 10z)): pixels over the 9 x 5 box see its full z extent, others only
  // the background.
  VolumeGeometry g;
  g.dimensions = {10, 6, 8};
  g.spacing = {1.0, 1.0, 0.5};
  g.origin = {-4.5, -2.5, 0.0};
  const Volume box(g, 400);
  const double alpha = 0.3;
  const ExactRaycaster exact(box, stepBelow(1000, alpha));
  const RayCamera camera({8, 0, 0, 0, 0, 8, 0, 0, 0, 0, -10, 20, 0, 0, 0, 1}, 32, 32);
  ExactSettings settings;
  settings.background = {0.1, 0.2, 0.3};
  const RgbaImage image = exact.render(camera, settings);
  const double a = -std::expm1(std::log1p(-alpha) * 3.5);  // the z extent: 7 x 0.5 mm
  int inside = 0, outside = 0;
  for (int py = 0; py < 32; ++py)
    for (int px = 0; px < 32; ++px) {
      const double x = 16.0 * (px + 0.5) / 32 - 8, y = 16.0 * (py + 0.5) / 32 - 8;
      const bool hit = std::abs(x) < 4.5 && std::abs(y) < 2.5;
      const float* p = image.pixel(px, py);
      for (int ch = 0; ch < 3; ++ch) {
        const double expected =
            hit ? kColour[ch] * a + (1 - a) * settings.background[ch] : settings.background[ch];
        ASSERT_NEAR(p[ch], expected, 1e-6) << px << "," << py;  // float image
      }
      ASSERT_NEAR(p[3], hit ? a : 0.0, 1e-6);
      ++(hit ? inside : outside);
    }
  EXPECT_EQ(inside, 18 * 10);  // 9 mm x 5 mm at 0.5 mm per pixel
  EXPECT_GT(outside, 0);
}

TEST(ExactRaycaster, SphereChordsMatchTheClosedForm) {
  // HU = |ijk - c|^2 stored exactly (integers); its trilinear interpolant is piecewise linear
  // along any ray (see interpolatedSquare). The TF absorbs below HU = R^2, so each ray's optical
  // depth is tau times its chord through the interpolated sphere, found here by bisection on
  // that closed form; the chord also lies between those of the true spheres bounding the surface.
  VolumeGeometry g;
  g.dimensions = {25, 25, 25};
  g.origin = {3.0, -2.0, 1.0};
  const Vec3 c{12, 12, 12};
  Volume v(g);
  for (int k = 0; k < 25; ++k)
    for (int j = 0; j < 25; ++j)
      for (int i = 0; i < 25; ++i)
        v.at(i, j, k) =
            static_cast<int16_t>((i - 12) * (i - 12) + (j - 12) * (j - 12) + (k - 12) * (k - 12));
  const double radius = 10.0, alpha = 0.05;
  const ExactRaycaster exact(v, stepBelow(radius * radius, alpha));
  const double tau = -std::log1p(-alpha);
  std::mt19937 rng(11);
  std::normal_distribution<double> n(0, 1);
  std::uniform_real_distribution<double> offset(-8.5, 8.5);
  for (int trial = 0; trial < 40; ++trial) {
    const Vec3 d = normalised({n(rng), n(rng), n(rng)});
    // A point at distance b from the centre, perpendicular to d.
    Vec3 side = normalised({d[1] - d[2], d[2] - d[0], d[0] - d[1]});
    const double b = std::abs(offset(rng));
    const Vec3 foot{c[0] + b * side[0], c[1] + b * side[1], c[2] + b * side[2]};
    auto hu = [&](double t) {
      return interpolatedSquare(
          {foot[0] + (t - 40) * d[0], foot[1] + (t - 40) * d[1], foot[2] + (t - 40) * d[2]}, c);
    };
    const auto [tIn, tOut] = levelCrossings(hu, 40 - 12, 40 + 12, radius * radius);
    const double chord = tOut - tIn;
    // The interpolant exceeds |x|^2 by at most 3/4 (sum of f (1 - f)): the surface lies between
    // the spheres of radius^2 R^2 - 3/4 and R^2.
    EXPECT_LE(chord, 2 * std::sqrt(radius * radius - b * b) + 1e-9) << "trial " << trial;
    EXPECT_GE(chord, 2 * std::sqrt(radius * radius - 0.75 - b * b) - 1e-9) << "trial " << trial;
    const Vec3 origin =
        g.voxelToWorld({foot[0] - 40 * d[0], foot[1] - 40 * d[1], foot[2] - 40 * d[2]});
    expectAbsorbing(exact.integrate(origin, d, {}), tau * chord, kColour,
                    "trial " + std::to_string(trial) + " b " + std::to_string(b));
  }
}

TEST(ExactRaycaster, LinearRampThroughLinearTfSegmentsMatchesTheClosedForm) {
  // HU = 25 i along x (exact for trilinear) from 0 to 600, crossed by an oblique ray whose HU
  // rises at k = 25 d_x / s_x per mm. Opacity is linear in HU on [0, 300] and on [300, 600]
  // (nodes 0.05, 0.35, 0.6: a kink at 300 the integrator must cut at), colour constant. On a
  // piece of length L where alpha is linear in t, with q = 1 - alpha going from q0 to qL, the
  // optical depth is -(1/u) int_0^L ln q dt = -(L/u) [qL ln qL - qL - q0 ln q0 + q0] / (qL - q0)
  // (-(L/u) ln q0 when q is constant), and the colour is c (1 - exp(-depth)).
  VolumeGeometry g;
  g.dimensions = {25, 6, 5};
  g.spacing = {0.5, 0.8, 1.2};
  Volume v(g);
  for (int k = 0; k < 5; ++k)
    for (int j = 0; j < 6; ++j)
      for (int i = 0; i < 25; ++i) v.at(i, j, k) = static_cast<int16_t>(25 * i);
  const double unit = 1.5;
  TransferFunction tf(unit);
  tf.addOpacity(-1024, 0.0);
  tf.addOpacity(0, 0.05);
  tf.addOpacity(300, 0.35);
  tf.addOpacity(600, 0.6);
  tf.addOpacity(3071, 0.6);
  tf.addColor(0, kColour);
  const ExactRaycaster exact(v, tf);
  auto opacity = [](double hu) {
    return hu <= 300 ? 0.05 + 0.3 * hu / 300 : 0.1 + 0.25 * hu / 300;
  };
  auto depthLinear = [&](double h0, double h1, double k) {
    const double L = (h1 - h0) / k, q0 = 1 - opacity(h0), qL = 1 - opacity(h1);
    if (q0 == qL) return -L * std::log(q0) / unit;
    return -L * (qL * std::log(qL) - qL - q0 * std::log(q0) + q0) / (qL - q0) / unit;
  };
  const Vec3 d = normalised({1.0, 0.3, -0.2});  // world axes = index axes here
  const double k = 25 * d[0] / 0.5;
  const double depth = depthLinear(0, 300, k) + depthLinear(300, 600, k);
  // From x = -0.5 mm (y 0.05, z 4.7) the ray enters at x = 0 and leaves at x = 12 mm, inside
  // the box's y and z all the way; backwards from x = 12.5 mm it crosses the same ramp falling.
  auto at = [&](double x) { return Vec3{x, 0.05 + 0.3 * (x + 0.5), 4.7 - 0.2 * (x + 0.5)}; };
  expectAbsorbing(exact.integrate(at(-0.5), d, {}), depth, kColour, "HU rising 0..600");
  expectAbsorbing(exact.integrate(at(12.5), {-d[0], -d[1], -d[2]}, {}), depth, kColour,
                  "HU falling 600..0");
}

TEST(ExactRaycaster, LinearColourRampAtConstantOpacityMatchesTheClosedForm) {
  // Constant tau, colour linear along the ray, c(t) = c0 + gamma t: C = int_0^L c tau e^{-tau t}
  // = c0 (1 - e^{-tau L}) + gamma [(1 - e^{-tau L}) / tau - L e^{-tau L}].
  VolumeGeometry g;
  g.dimensions = {33, 3, 3};
  g.spacing = {0.75, 1.0, 1.0};
  Volume v(g);
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 33; ++i) v.at(i, j, k) = static_cast<int16_t>(100 + 20 * i);
  TransferFunction tf;
  const double alpha = 0.2;
  tf.addOpacity(-1024, alpha);
  tf.addOpacity(3071, alpha);
  tf.addColor(100, {0.0, 1.0, 0.2});
  tf.addColor(740, {1.0, 0.0, 0.6});
  const ExactRaycaster exact(v, tf);
  const double tau = -std::log1p(-alpha), L = 32 * 0.75;
  const ExactRadiance r = exact.integrate({-5.0, 1.0, 1.0}, {1.0, 0.0, 0.0}, {});
  const double e = std::exp(-tau * L);
  expectClose(r.alpha, 1 - e, "alpha");
  const double c0[3] = {0.0, 1.0, 0.2}, c1[3] = {1.0, 0.0, 0.6};
  for (int ch = 0; ch < 3; ++ch) {
    const double gamma = (c1[ch] - c0[ch]) / L;
    const double expected = c0[ch] * (1 - e) + gamma * ((1 - e) / tau - L * e);
    expectClose(r.colour[ch], expected, "channel " + std::to_string(ch));
  }
}

TEST(ExactRaycaster, AgreesWithBruteForceQuadratureOnARandomVolume) {
  // No closed form for a random trilinear field (HU a cubic in t inside each cell, with every
  // term of the trilinear expansion), so the check is a brute-force sum with Volume::sample and
  // the TF itself: 2e5 midpoint slabs per ray, each slab's alpha = 1 - exp(-tau dt). The sum
  // converges to EXACT as dt shrinks (to 6e-8 at 5e4 slabs, 5e-9 at 2e5, measured): tolerance
  // 1e-7 absolute.
  VolumeGeometry g;
  g.dimensions = {7, 6, 8};
  g.spacing = {1.2, 0.9, 1.0};
  Volume v(g);
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> hu(-400, 900);
  // Air on the border, so that nothing visible lies near the box faces: the sum needs no clip.
  for (int k = 0; k < 8; ++k)
    for (int j = 0; j < 6; ++j)
      for (int i = 0; i < 7; ++i) {
        const bool border = i == 0 || j == 0 || k == 0 || i == 6 || j == 5 || k == 7;
        v.at(i, j, k) = static_cast<int16_t>(border ? -1000 : hu(rng));
      }
  const TransferFunction tf = shippedPreset("cardiac");
  const ExactRaycaster exact(v, tf);
  std::normal_distribution<double> n(0, 1);
  for (int trial = 0; trial < 6; ++trial) {
    const Vec3 d = normalised({n(rng), n(rng), n(rng)});
    const Vec3 centre =
        g.voxelToWorld({3.0 + 0.5 * n(rng), 2.5 + 0.5 * n(rng), 3.5 + 0.5 * n(rng)});
    const Vec3 o{centre[0] - 20 * d[0], centre[1] - 20 * d[1], centre[2] - 20 * d[2]};
    const int slabs = 200000;
    const double dt = 40.0 / slabs;
    double transmittance = 1, colour[3] = {0, 0, 0};
    for (int i = 0; i < slabs; ++i) {
      const double t = (i + 0.5) * dt;
      const Vec3 ijk = g.worldToVoxel({o[0] + t * d[0], o[1] + t * d[1], o[2] + t * d[2]});
      if (ijk[0] < 0 || ijk[1] < 0 || ijk[2] < 0 || ijk[0] > 6 || ijk[1] > 5 || ijk[2] > 7)
        continue;
      const double h = v.sample(ijk[0], ijk[1], ijk[2]);
      const double a = -std::expm1(-tf.extinction(h) * dt);
      const Rgb c = tf.color(h);
      for (int ch = 0; ch < 3; ++ch) colour[ch] += transmittance * a * c[ch];
      transmittance *= 1 - a;
    }
    const ExactRadiance r = exact.integrate(o, d, {});
    ASSERT_TRUE(r.hit);
    EXPECT_NEAR(r.alpha, 1 - transmittance, 1e-7) << "trial " << trial;
    for (int ch = 0; ch < 3; ++ch) EXPECT_NEAR(r.colour[ch], colour[ch], 1e-7) << "trial " << trial;
    EXPECT_GT(r.alpha, 0.05) << "trial " << trial;  // the ray met something visible
  }
}

TEST(ExactRaycaster, MipFindsTheTrueMaximumBetweenSamples) {
  // Random HU, oblique rays: the exact maximum is at least every densely sampled value and
  // exceeds their maximum by no more than the trilinear field can rise between samples.
  VolumeGeometry g;
  g.dimensions = {12, 10, 9};
  Volume v(g);
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> hu(-500, 1500);
  for (std::size_t i = 0; i < v.voxelCount(); ++i) v.data()[i] = static_cast<int16_t>(hu(rng));
  TransferFunction tf;
  tf.addOpacity(-1024, 0.0);
  tf.addOpacity(3071, 1.0);
  tf.addColor(-1024, {0, 0, 0});
  tf.addColor(3071, {1, 1, 1});
  const ExactRaycaster exact(v, tf);
  ExactSettings mip, minip;
  mip.blend = ExactBlend::Mip;
  minip.blend = ExactBlend::MinIp;
  std::normal_distribution<double> n(0, 1);
  for (int trial = 0; trial < 20; ++trial) {
    const Vec3 d = normalised({n(rng), n(rng), n(rng)});
    const Vec3 o{5.5 - 30 * d[0], 4.5 - 30 * d[1], 4.0 - 30 * d[2]};
    double sampledMax = -1e9, sampledMin = 1e9;
    for (double t = 0; t < 60; t += 1e-3) {
      const Vec3 p{o[0] + t * d[0], o[1] + t * d[1], o[2] + t * d[2]};
      if (p[0] < 0 || p[1] < 0 || p[2] < 0 || p[0] > 11 || p[1] > 9 || p[2] > 8) continue;
      const double s = v.sample(p[0], p[1], p[2]);
      sampledMax = std::max(sampledMax, s);
      sampledMin = std::min(sampledMin, s);
    }
    // Opacity rises linearly with HU (by (1 - 1e-6) / 4095 per HU, the TF's cap at 1 - 1e-6),
    // so the opacity tells the extreme HU: slopes are below 2000 sqrt(3) HU/mm, so between
    // samples 1e-3 mm apart the field rises by less than 4 HU.
    const double perHu = (1 - 1e-6) / 4095;
    const double aMax = exact.integrate(o, d, mip).alpha, aMin = exact.integrate(o, d, minip).alpha;
    EXPECT_GE(aMax, tf.opacity(sampledMax) - 1e-12);
    EXPECT_LE(aMax, tf.opacity(sampledMax) + 4 * perHu);
    EXPECT_LE(aMin, tf.opacity(sampledMin) + 1e-12);
    EXPECT_GE(aMin, tf.opacity(sampledMin) - 4 * perHu);
  }
}

TEST(ExactRaycaster, RefusesBadSettingsAndGeometry) {
  VolumeGeometry g;
  g.dimensions = {4, 4, 4};
  const Volume v(g);
  const ExactRaycaster exact(v, shippedPreset("cardiac"));
  const RayCamera camera({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, -1, 5, 0, 0, 0, 1}, 4, 4);
  ExactSettings s;
  s.tolerance = 0.0;
  EXPECT_THROW(exact.render(camera, s), std::invalid_argument);
  s.tolerance = 1e-6;
  s.background[1] = std::nan("");
  EXPECT_THROW(exact.render(camera, s), std::invalid_argument);
  VolumeGeometry bad = g;
  bad.spacing[0] = 0.0;
  const Volume badVolume(bad);
  EXPECT_THROW(ExactRaycaster(badVolume, shippedPreset("cardiac")), std::invalid_argument);
}
