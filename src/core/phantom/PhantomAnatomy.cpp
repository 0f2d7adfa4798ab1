#include "core/phantom/PhantomAnatomy.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>

namespace cardio {

namespace {

constexpr double kPi = 3.14159265358979323846;

Vec3 add3(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
Vec3 scale3(const Vec3& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
double dot3(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3 cross3(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Vec3 unit3(const Vec3& a) { return scale3(a, 1.0 / std::sqrt(dot3(a, a))); }

// Volume (mm^3) of the ellipsoid with semi-axes a, b, c between the planes w0 <= w <= w1
// perpendicular to its c axis (w from the centre, -c <= w0 <= w1 <= c):
// pi a b integral of (1 - w^2 / c^2) dw.
double ellipsoidSlab(double a, double b, double c, double w0, double w1) {
  return kPi * a * b * ((w1 - w0) - (w1 * w1 * w1 - w0 * w0 * w0) / (3 * c * c));
}

// The root of an increasing function on [lo, hi].
double solveIncreasing(const std::function<double(double)>& f, double target, double lo,
                       double hi) {
  for (int i = 0; i < 80; ++i) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) < target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// LV cavity at end-diastole: prolate ellipsoid cap, radius a, half-length L, cut at beta L
// above its equator (the mitral plane); the cavity apex stays put while the base descends.
constexpr double kLvRadius = 25, kLvHalfLength = 68, kLvCut = 0.25;
constexpr double kLongitudinalShortening = 0.25;  // fraction of (1 - V/EDV)
constexpr double kLvWall = 10, kApexWallRatio = 0.8, kValveRing = 3;
// RV crescent: thickness added to the LV epicardium along u, v, w at end-diastole.
constexpr double kRvGrowth[3] = {22, 6, 10};
constexpr double kRvApexAboveLvApex = 22, kRvWall = 4, kRvEfRatio = 0.85;
constexpr double kAtrialWall = 3, kAtrialMinRatio = 0.55, kSeptumU = 8;
const Vec3 kLaSemiAxes{22, 28, 22}, kRaSemiAxes{22, 26, 24};  // largest (end-systole)
constexpr double kLaV = 10, kRaV = -2;
// Aortic root (heart frame, beside the LV base) and the open valve's radius.
const Vec3 kAorticRoot{6, -26, -10};
constexpr double kAorticValveRadius = 7, kEjectionStart = 0.05;

double lvCapFactor() { return (1 + kLvCut) - (1 + std::pow(kLvCut, 3)) / 3; }

}  // namespace

struct PhantomAnatomy::Heart {
  Vec3 origin, u, v, w;  // mitral plane centre at end-diastole; w points base to apex
  Mat3 axes;
  double a, L, c, base;  // LV cavity radius, half-length, centre and base plane along w
  double A, C;           // LV epicardium semi-axes
  Vec3 rv;               // RV crescent outer semi-axes
  double rvTop;          // RV apical cut plane along w
  Vec3 la, ra;           // atrial centres (heart frame)
  Vec3 laAxes, raAxes;
  double lvMl, rvMl, laMl, raMl;

  Vec3 at(double pu, double pv, double pw) const {
    return add3(origin, add3(scale3(u, pu), add3(scale3(v, pv), scale3(w, pw))));
  }
  Vec3 at(const Vec3& p) const { return at(p[0], p[1], p[2]); }
  // Plane w = pw as the clip "keep w >= pw" (normal -w) or "keep w <= pw" (normal +w).
  double wOffset(double pw) const { return dot3(w, origin) + pw; }
};

PhantomAnatomy::PhantomAnatomy(double rrFraction, double ejectionFraction, bool aorticValveOpen)
    : layers_(LayerCount) {
  const Heart h = heartAt(rrFraction, ejectionFraction);
  const double t = rrFraction - std::floor(rrFraction);
  if (aorticValveOpen && t > kEjectionStart && t < PhantomMotion::kEndSystole)
    addAorticValveOpening(h);
  addThorax();
  addPericardialFat(heartAt(0, ejectionFraction));
  addGreatVessels(h);
  addCoronaries(h);
  addChambers(h);
  for (int layer = 0; layer < LayerCount; ++layer) {
    if (layer == Vessel) staticCount_ = solids_.size();
    for (auto& solid : layers_[layer]) solids_.push_back(std::move(solid));
  }
  layers_.clear();
}

PhantomAnatomy::Heart PhantomAnatomy::heartAt(double rrFraction, double ejectionFraction) {
  const PhantomMotion motion(ejectionFraction);
  Heart h;
  h.origin = {-8, -4, 28};
  h.w = unit3({0.55, -0.45, -0.70});
  h.u = unit3(cross3(cross3(h.w, {-0.75, -0.65, 0.1}), h.w));
  h.v = cross3(h.w, h.u);
  h.axes = Mat3{{h.u, h.v, h.w}};

  // LV: V(t) = EDV f(t) = pi a^2 L k with L shortened longitudinally and a from the volume.
  const double f = motion.ventricularVolume(rrFraction);
  const double sL = 1 - kLongitudinalShortening * (1 - f);
  h.L = kLvHalfLength * sL;
  h.a = kLvRadius * std::sqrt(f / sL);
  const double apex = kLvHalfLength * (1 + kLvCut);
  h.c = apex - h.L;
  h.base = h.c - kLvCut * h.L;
  const double edv = kPi * kLvRadius * kLvRadius * kLvHalfLength * lvCapFactor();
  h.lvMl = edv * f / 1000;

  // Myocardium is incompressible: the wall thickens until its volume equals end-diastole's.
  auto epicardium = [](double a, double L, double c, double base, double t) {
    const double C = L + kApexWallRatio * t;
    return ellipsoidSlab(a + t, a + t, C, base - kValveRing - c, C);
  };
  const double c0 = kLvCut * kLvHalfLength;
  const double myocardium = epicardium(kLvRadius, kLvHalfLength, c0, 0, kLvWall) - edv;
  const double wall = solveIncreasing(
      [&](double t) { return epicardium(h.a, h.L, h.c, h.base, t); }, myocardium + edv * f, 0, 60);
  h.A = h.a + wall;
  h.C = h.L + kApexWallRatio * wall;

  // RV: half of the slab between the epicardium and a coaxial ellipsoid grown by lambda.
  h.rvTop = apex - kRvApexAboveLvApex;
  auto rvVolume = [&](double A, double C, double base, double c, double lambda) {
    const double w0 = base - c, w1 = h.rvTop - c;
    return 0.5 * (ellipsoidSlab(A + kRvGrowth[0] * lambda, A + kRvGrowth[1] * lambda,
                                C + kRvGrowth[2] * lambda, w0, w1) -
                  ellipsoidSlab(A, A, C, w0, w1));
  };
  const double rvEdv =
      rvVolume(kLvRadius + kLvWall, kLvHalfLength + kApexWallRatio * kLvWall, 0, c0, 1.0);
  const double rvTarget =
      rvEdv * motion.ventricularVolume(rrFraction, kRvEfRatio * ejectionFraction);
  const double lambda = solveIncreasing(
      [&](double l) { return rvVolume(h.A, h.C, h.base, h.c, l); }, rvTarget, 0.01, 5);
  h.rv = {h.A + kRvGrowth[0] * lambda, h.A + kRvGrowth[1] * lambda, h.C + kRvGrowth[2] * lambda};
  h.rvMl = rvTarget / 1000;

  // Atria: full ellipsoids hanging behind the AV plane, filling as it descends.
  const double fill = motion.atrialFilling(rrFraction);
  const double s = std::cbrt(kAtrialMinRatio + (1 - kAtrialMinRatio) * fill);
  h.laAxes = scale3(kLaSemiAxes, s);
  h.raAxes = scale3(kRaSemiAxes, s);
  const double gap = kValveRing + kAtrialWall + 1;
  h.la = {kSeptumU - 2 - h.laAxes[0], kLaV, h.base - gap - h.laAxes[2]};
  h.ra = {kSeptumU + 2 + h.raAxes[0], kRaV, h.base - gap - h.raAxes[2]};
  h.laMl = 4.0 / 3 * kPi * h.laAxes[0] * h.laAxes[1] * h.laAxes[2] / 1000;
  h.raMl = 4.0 / 3 * kPi * h.raAxes[0] * h.raAxes[1] * h.raAxes[2] / 1000;
  return h;
}

const PhantomChamber& PhantomAnatomy::chamber(const std::string& name) const {
  for (const auto& c : chambers_)
    if (c.name == name) return c;
  throw std::invalid_argument("phantom: no chamber '" + name + "'");
}

void PhantomAnatomy::add(Layer layer, PhantomSolid solid) {
  layers_[layer].push_back(std::move(solid));
}

void PhantomAnatomy::addTube(Layer layer, const std::vector<Vec3>& path, double radius, double hu) {
  for (std::size_t i = 0; i + 1 < path.size(); ++i)
    add(layer, PhantomSolid::capsule(path[i], path[i + 1], radius, hu));
}

void PhantomAnatomy::addChambers(const Heart& h) {
  const Vec3 lvCentre = h.at(0, 0, h.c);
  const Vec3 minusW = scale3(h.w, -1), minusU = scale3(h.u, -1);
  // LV: cavity cap above the mitral plane, myocardium closed by a valve ring above it.
  add(Wall, PhantomSolid::ellipsoid(lvCentre, h.axes, {h.A, h.A, h.C}, kMyocardiumHu)
                .clip(minusW, -h.wOffset(h.base - kValveRing)));
  PhantomSolid lv = PhantomSolid::ellipsoid(lvCentre, h.axes, {h.a, h.a, h.L}, kLeftBloodHu)
                        .clip(minusW, -h.wOffset(h.base));
  // RV: the +u half of the crescent between the epicardium and the grown ellipsoid.
  const double centreU = dot3(h.u, lvCentre);
  add(Wall, PhantomSolid::ellipsoid(lvCentre, h.axes,
                                    {h.rv[0] + kRvWall, h.rv[1] + kRvWall, h.rv[2] + kRvWall},
                                    kMyocardiumHu)
                .clip(minusU, -centreU + kRvWall)
                .clip(minusW, -h.wOffset(h.base - kValveRing))
                .clip(h.w, h.wOffset(h.rvTop + kRvWall)));
  PhantomSolid rv = PhantomSolid::ellipsoid(lvCentre, h.axes, h.rv, kRightBloodHu);
  rv.hollow({h.A, h.A, h.C})
      .clip(minusU, -centreU)
      .clip(minusW, -h.wOffset(h.base))
      .clip(h.w, h.wOffset(h.rvTop));
  auto grown = [](const Vec3& r) {
    return Vec3{r[0] + kAtrialWall, r[1] + kAtrialWall, r[2] + kAtrialWall};
  };
  add(Wall, PhantomSolid::ellipsoid(h.at(h.la), h.axes, grown(h.laAxes), kMyocardiumHu));
  add(Wall, PhantomSolid::ellipsoid(h.at(h.ra), h.axes, grown(h.raAxes), kMyocardiumHu));
  PhantomSolid la = PhantomSolid::ellipsoid(h.at(h.la), h.axes, h.laAxes, kLeftBloodHu);
  PhantomSolid ra = PhantomSolid::ellipsoid(h.at(h.ra), h.axes, h.raAxes, kRightBloodHu);
  chambers_ = {{"LV", lv, h.lvMl, kLeftBloodHu},
               {"RV", rv, h.rvMl, kRightBloodHu},
               {"LA", la, h.laMl, kLeftBloodHu},
               {"RA", ra, h.raMl, kRightBloodHu}};
  for (const auto& c : chambers_) add(Cavity, c.cavity);
}

void PhantomAnatomy::addAorticValveOpening(const Heart& h) {
  // From inside the LV base, next to its wall on the aortic side, to the root's centre: a neck
  // narrower than both the LV and the aorta, the case the blood-pool leak guard must cut. It is
  // the first cavity solid, so the chambers override it where they meet.
  const double edge = h.a * std::sqrt(1 - kLvCut * kLvCut);  // LV cavity radius at the base
  const Vec3 inside = h.at(0, -(edge - kAorticValveRadius), h.base + 4);
  const Vec3 root = h.at(kAorticRoot[0], kAorticRoot[1], h.base + kAorticRoot[2]);
  add(Cavity, PhantomSolid::capsule(inside, root, kAorticValveRadius, kLeftBloodHu));
}

void PhantomAnatomy::addPericardialFat(const Heart& h) {
  // A static sac hugging the heart at end-diastole: the heart's outer ellipsoids grown by a
  // few millimetres, so fat fills the grooves and the space the heart leaves in systole.
  const Vec3 lvCentre = h.at(0, 0, h.c);
  const double ring = -h.wOffset(h.base - kValveRing - 8);
  add(Fat, PhantomSolid::ellipsoid(lvCentre, h.axes, {h.A + 6, h.A + 6, h.C + 6}, kFatHu)
               .clip(scale3(h.w, -1), ring));
  add(Fat,
      PhantomSolid::ellipsoid(lvCentre, h.axes, {h.rv[0] + 9, h.rv[1] + 9, h.rv[2] + 9}, kFatHu)
          .clip(scale3(h.u, -1), -dot3(h.u, lvCentre) + 9)
          .clip(scale3(h.w, -1), ring));
  for (const auto& [centre, axes] : {std::pair{h.la, h.laAxes}, std::pair{h.ra, h.raAxes}})
    add(Fat, PhantomSolid::ellipsoid(h.at(centre), h.axes, {axes[0] + 7, axes[1] + 7, axes[2] + 7},
                                     kFatHu));
}

void PhantomAnatomy::addThorax() {
  const Mat3 I = identityMatrix();
  // Body with a subcutaneous fat layer; the ellipses run far beyond the field of view in z.
  add(Body, PhantomSolid::ellipsoid({0, 12, 0}, I, {165, 110, 4000}, kFatHu));
  add(Body, PhantomSolid::ellipsoid({0, 12, 0}, I, {153, 99, 4000}, kBodyHu));
  // Lungs, kept off the midline; the mediastinum between them stays soft tissue.
  add(Lung, PhantomSolid::ellipsoid({-72, 18, 30}, I, {64, 74, 190}, kLungHu).clip({1, 0, 0}, -14));
  add(Lung, PhantomSolid::ellipsoid({74, 18, 30}, I, {64, 74, 190}, kLungHu).clip({-1, 0, 0}, -16));
  // Diaphragm dome over the liver.
  add(Abdomen, PhantomSolid::ellipsoid({-25, 12, -175}, I, {150, 105, 105}, 60));
  // Spine: a disc column with vertebral bodies and posterior arches every 28 mm.
  const double spineY = 66, spineR = 17;
  add(Bone, PhantomSolid::cylinder({0, spineY, -400}, {0, spineY, 400}, spineR, 90));
  for (double z = -140; z <= 140; z += 28) {
    add(Bone, PhantomSolid::cylinder({0, spineY, z - 11}, {0, spineY, z + 11}, spineR, 750));
    for (double side : {-1.0, 1.0}) {
      add(Bone, PhantomSolid::capsule({side * 10, spineY + 12, z + 4},
                                      {side * 11, spineY + 26, z + 4}, 5, 900));
      add(Bone,
          PhantomSolid::capsule({side * 11, spineY + 26, z + 4}, {0, spineY + 40, z + 2}, 4, 900));
      add(Bone, PhantomSolid::capsule({side * 11, spineY + 24, z + 4},
                                      {side * 34, spineY + 30, z + 6}, 5, 900));
    }
    add(Bone, PhantomSolid::capsule({0, spineY + 40, z + 2}, {0, spineY + 58, z - 8}, 4, 900));
  }
  // Ribs: tubes along the chest wall from the transverse processes to the costal cartilage,
  // sloping down towards the front.
  for (double z0 = -150; z0 <= 170; z0 += 25) {
    for (double side : {-1.0, 1.0}) {
      std::vector<Vec3> rib;
      for (int i = 0; i <= 16; ++i) {
        const double psi = 0.30 + 2.45 * i / 16.0;
        rib.push_back({side * (34 + 100 * std::sin(psi)), 12 + 86 * std::cos(psi) + 2,
                       z0 + 12 - 45 * (psi / kPi)});
      }
      rib.front() = {side * 34, spineY + 30, z0 + 12};
      addTube(Bone, rib, 5, 850);
    }
  }
  // Sternum: a flat bar of three fused tubes behind the anterior chest wall.
  for (double x : {-9.0, 0.0, 9.0})
    add(Bone, PhantomSolid::capsule({x, -78, -60}, {x, -78, 130}, 6, 650));
}

void PhantomAnatomy::addGreatVessels(const Heart& h) {
  // Aorta: root at the LV outflow, ascending to the right, arch, descending left of the spine.
  const Vec3 root = h.at(kAorticRoot[0], kAorticRoot[1], h.base + kAorticRoot[2]);
  addTube(Vessel,
          {root,
           add3(root, {-6, -4, 22}),
           {-12, -18, 55},
           {-6, -8, 78},
           {12, 20, 80},
           {24, 40, 62},
           {26, 44, 20},
           {24, 42, -60},
           {20, 40, -160}},
          14, kLeftBloodHu);
  // Pulmonary trunk from the RV outflow tract, then the left and right pulmonary arteries.
  const Vec3 outflow = h.at(40, -36, h.base + 4);
  const Vec3 bifurcation{18, -8, 50};
  addTube(Vessel, {outflow, add3(outflow, {2, 2, 20}), bifurcation}, 13, kRightBloodHu);
  addTube(Vessel, {bifurcation, {45, 8, 50}, {70, 20, 40}}, 10, kRightBloodHu);
  addTube(Vessel, {bifurcation, {-10, 2, 56}, {-40, 14, 50}, {-70, 18, 42}}, 10, kRightBloodHu);
  // Venae cavae into the RA, pulmonary veins into the LA.
  const Vec3 ra = h.at(h.ra);
  addTube(Vessel, {{-30, -5, 140}, {-30, -5, 60}, add3(ra, {0, 0, 10})}, 10, kRightBloodHu);
  addTube(Vessel, {{-18, 30, -200}, {-18, 28, -70}, add3(ra, {0, 5, -5})}, 12, kRightBloodHu);
  const Vec3 la = h.at(h.la);
  for (double side : {-1.0, 1.0})
    for (double dz : {-14.0, 12.0})
      addTube(Vessel, {add3(la, {0, 6, dz}), add3(la, {side * 55, 20, dz + 4})}, 6, kLeftBloodHu);
}

void PhantomAnatomy::addCoronaries(const Heart& h) {
  // Points on the epicardium (or the RV free wall) at polar angle theta from the apex and
  // azimuth phi in the u-v plane, lifted off it by the vessel's radius so they ride on it.
  auto onSurface = [&](const Vec3& semi, double theta, double phi, double lift) {
    const Vec3 q{semi[0] * std::sin(theta) * std::cos(phi),
                 semi[1] * std::sin(theta) * std::sin(phi), semi[2] * std::cos(theta)};
    const Vec3 n =
        unit3({q[0] / (semi[0] * semi[0]), q[1] / (semi[1] * semi[1]), q[2] / (semi[2] * semi[2])});
    return h.at(add3({q[0], q[1], h.c + q[2]}, scale3(n, lift)));
  };
  const Vec3 lvEpi{h.A, h.A, h.C};
  const Vec3 rvEpi{h.rv[0] + kRvWall, h.rv[1] + kRvWall, h.rv[2] + kRvWall};
  auto thetaAt = [&](const Vec3& semi, double pw) {
    return std::acos(std::clamp((pw - h.c) / semi[2], -1.0, 1.0));
  };
  const double baseTheta = thetaAt(lvEpi, h.base + 3);
  const double grooveTheta = thetaAt(rvEpi, h.base + 3);
  std::vector<Vec3> lad, lcx, rca;
  const double anterior = -kPi / 2 - 0.12;
  for (int i = 0; i <= 14; ++i)
    lad.push_back(onSurface(lvEpi, baseTheta - (baseTheta - 0.25) * i / 14.0, anterior, 1.8));
  for (int i = 0; i <= 12; ++i)
    lcx.push_back(onSurface(lvEpi, baseTheta, anterior - 0.2 - 2.2 * i / 12.0, 1.5));
  for (int i = 0; i <= 14; ++i)
    rca.push_back(onSurface(rvEpi, grooveTheta, -kPi / 2 + kPi * i / 14.0, 1.8));
  for (int i = 1; i <= 8; ++i)  // posterior descending branch down the inferior groove
    rca.push_back(onSurface(lvEpi, baseTheta - (baseTheta - 0.6) * i / 8.0, kPi / 2 + 0.1, 1.5));
  const Vec3 root = h.at(6, -26, h.base - 10);
  addTube(Coronary, {add3(root, {4, -6, 0}), lad.front()}, 2.0, kLeftBloodHu);
  addTube(Coronary, lad, 1.6, kLeftBloodHu);
  addTube(Coronary, lcx, 1.4, kLeftBloodHu);
  addTube(Coronary, {add3(root, {-8, -8, -4}), rca.front()}, 1.8, kLeftBloodHu);
  addTube(Coronary, rca, 1.6, kLeftBloodHu);
}

}  // namespace cardio
