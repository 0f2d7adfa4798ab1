#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>

#include "core/phantom/HeartPhantom.h"

using namespace cardio;

namespace {

// Chamber volume recovered from the voxels alone: with noise=0 a voxel's HU is the
// volume-weighted mix of blood and the myocardium wrapping the cavity, so the blood fraction
// (HU - wall) / (blood - wall) summed over every voxel the cavity may reach is its volume. The
// region is all voxels whose centre lies within half a voxel diagonal of the analytic cavity.
struct Measurement {
  double ml = 0;
  int minHu = 32767, maxHu = -32768;
  long partialVoxels = 0;
};

Measurement measure(const Volume& v, const PhantomChamber& chamber) {
  const VolumeGeometry& g = v.geometry();
  const Vec3& s = g.spacing;
  const double halfDiagonal = 0.5 * std::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
  const Vec3 lo = g.worldToVoxel(chamber.cavity.lower());
  const Vec3 hi = g.worldToVoxel(chamber.cavity.upper());
  int from[3], to[3];
  for (int a = 0; a < 3; ++a) {
    from[a] = std::max(0, static_cast<int>(std::floor(lo[a])) - 2);
    to[a] = std::min(g.dimensions[a] - 1, static_cast<int>(std::ceil(hi[a])) + 2);
  }
  const double wall = PhantomAnatomy::kMyocardiumHu;
  Measurement m;
  double fraction = 0;
  for (int k = from[2]; k <= to[2]; ++k)
    for (int j = from[1]; j <= to[1]; ++j)
      for (int i = from[0]; i <= to[0]; ++i) {
        const Vec3 p = g.voxelToWorld({double(i), double(j), double(k)});
        if (chamber.cavity.bound(p) > halfDiagonal) continue;
        const int hu = v.at(i, j, k);
        m.minHu = std::min(m.minHu, hu);
        m.maxHu = std::max(m.maxHu, hu);
        if (hu > wall + 1 && hu < chamber.bloodHu - 1) ++m.partialVoxels;
        fraction += (hu - wall) / (chamber.bloodHu - wall);
      }
  m.ml = fraction * s[0] * s[1] * s[2] / 1000;
  return m;
}

// One noise-free default-size phantom shared by the volume tests: five phases (0, 20, 40, 60,
// 80 %), so end-diastole and the end-systolic plateau (35-45 %) are both sampled.
class DefaultPhantom : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    phantom_ = std::make_unique<HeartPhantom>(PhantomOptions::parse("noise=0,phases=5"));
    series_ = std::make_unique<PhaseSeries>(phantom_->generate());
  }
  static void TearDownTestSuite() {
    series_.reset();
    phantom_.reset();
  }
  static std::unique_ptr<HeartPhantom> phantom_;
  static std::unique_ptr<PhaseSeries> series_;
};
std::unique_ptr<HeartPhantom> DefaultPhantom::phantom_;
std::unique_ptr<PhaseSeries> DefaultPhantom::series_;

}  // namespace

TEST_F(DefaultPhantom, GeometryIsCentredAndHonoursTheFieldOfView) {
  ASSERT_EQ(series_->size(), 5u);
  const VolumeGeometry& g = series_->geometry();
  EXPECT_EQ(g.dimensions, (std::array<int, 3>{192, 192, 192}));
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(g.spacing[a] * 192, 200.0, 1e-9);
    EXPECT_NEAR(g.origin[a] + 0.5 * g.extent()[a], 0.0, 1e-9);
  }
  EXPECT_NEAR(series_->rrIntervalMs(), 60000.0 / 72, 1e-9);
  for (std::size_t k = 0; k < 5; ++k) EXPECT_DOUBLE_EQ(series_->phase(k).rrPercent, 20.0 * k);
}

TEST_F(DefaultPhantom, EveryChamberVolumeMatchesTheClosedFormTruth) {
  const PhantomTruth truth = phantom_->truth();
  double worst = 0;
  for (int k = 0; k < 5; ++k) {
    const PhantomAnatomy anatomy = phantom_->anatomy(k);
    for (const PhantomChamber& c : anatomy.chambers()) {
      const Measurement m = measure(series_->phase(k).volume, c);
      EXPECT_DOUBLE_EQ(truth.chamberMl.at(c.name)[k], c.volumeMl);
      EXPECT_NEAR(m.ml, c.volumeMl, 0.01 * c.volumeMl) << c.name << " phase " << k;
      // Only the cavity's blood and its own wall lie in the region, with partial-volume voxels
      // at the boundary.
      EXPECT_GE(m.minHu, PhantomAnatomy::kMyocardiumHu) << c.name << " phase " << k;
      EXPECT_LE(m.maxHu, c.bloodHu) << c.name << " phase " << k;
      EXPECT_GT(m.partialVoxels, 500) << c.name << " phase " << k;
      worst = std::max(worst, std::abs(m.ml - c.volumeMl) / c.volumeMl);
    }
  }
  // Sub-rows integrated exactly along x make the partial-volume sum nearly exact.
  EXPECT_LT(worst, 0.002);
  std::cout << "worst chamber volume error " << 100 * worst << " %\n";
}

TEST_F(DefaultPhantom, EjectionFractionFromVoxelsMatchesTheRequest) {
  const double edv = measure(series_->phase(0).volume, phantom_->anatomy(0).chamber("LV")).ml;
  const double esv = measure(series_->phase(2).volume, phantom_->anatomy(2).chamber("LV")).ml;
  EXPECT_NEAR((edv - esv) / edv, 0.60, 0.01);
  EXPECT_NEAR(phantom_->truth().ejectionFraction, 0.60, 0.005);
}

TEST_F(DefaultPhantom, ContainsTheTissuesOfAChest) {
  const Volume& v = series_->phase(0).volume;
  auto count = [&](int lo, int hi) {
    long n = 0;
    for (std::size_t i = 0; i < v.voxelCount(); ++i) n += v.data()[i] >= lo && v.data()[i] <= hi;
    return n;
  };
  const double ml = v.spacing()[0] * v.spacing()[1] * v.spacing()[2] / 1000;
  EXPECT_GT(count(-1000, -1000) * ml, 50);  // air in front of the chest
  EXPECT_GT(count(-850, -850) * ml, 1000);  // lungs
  EXPECT_GT(count(-100, -100) * ml, 50);    // fat
  EXPECT_GT(count(40, 40) * ml, 500);       // soft tissue
  EXPECT_GT(count(100, 100) * ml, 150);     // myocardium
  EXPECT_GT(count(360, 360) * ml, 100);     // right heart blood
  EXPECT_GT(count(420, 420) * ml, 150);     // left heart and aortic blood
  EXPECT_GT(count(700, 1200) * ml, 50);     // spine, ribs, sternum
}

TEST(HeartPhantom, ChosenEjectionFractionIsVoxelised) {
  const HeartPhantom phantom(PhantomOptions::parse("noise=0,phases=5,ef=45"));
  const PhaseSeries series = phantom.generate();
  const double edv = measure(series.phase(0).volume, phantom.anatomy(0).chamber("LV")).ml;
  const double esv = measure(series.phase(2).volume, phantom.anatomy(2).chamber("LV")).ml;
  EXPECT_NEAR((edv - esv) / edv, 0.45, 0.01);
  EXPECT_NEAR(phantom.truth().ejectionFraction, 0.45, 0.005);
}

TEST(HeartPhantom, AnisotropicSpacingKeepsThePhysicalHeart) {
  // The paper's 0.39 x 0.39 x 0.75 mm voxels; this field of view (109 x 109 x 105 mm, centred
  // like every phantom on the origin) holds the whole LV.
  const HeartPhantom phantom(
      PhantomOptions::parse("dims=280x280x140,spacing=0.39x0.39x0.75,noise=0,phases=2"));
  const PhaseSeries series = phantom.generate();
  EXPECT_DOUBLE_EQ(series.geometry().spacing[2], 0.75);
  EXPECT_NEAR(series.geometry().origin[2], -0.5 * 139 * 0.75, 1e-9);
  for (int k = 0; k < 2; ++k) {
    const PhantomChamber lv = phantom.anatomy(k).chamber("LV");
    const Measurement m = measure(series.phase(k).volume, lv);
    EXPECT_NEAR(m.ml, lv.volumeMl, 0.01 * lv.volumeMl) << "phase " << k;
    EXPECT_NEAR(lv.volumeMl,
                HeartPhantom(PhantomOptions::parse("phases=2")).truth().chamberMl.at("LV")[k],
                1e-9);
  }
}

TEST(HeartPhantom, CavitiesNeverOverlap) {
  for (double t : {0.0, 0.2, 0.4, 0.7, 0.9}) {
    const PhantomAnatomy anatomy(t, 0.6);
    long blood = 0;
    for (double x = -100; x <= 100; x += 1.5)
      for (double y = -100; y <= 100; y += 1.5)
        for (double z = -100; z <= 100; z += 1.5) {
          int inside = 0;
          for (const auto& c : anatomy.chambers()) inside += c.cavity.contains({x, y, z});
          ASSERT_LE(inside, 1) << "at " << x << ", " << y << ", " << z << ", t = " << t;
          blood += inside;
        }
    EXPECT_GT(blood, 0);
  }
}

TEST(HeartPhantom, SameSeedSameVoxelsOtherSeedOtherNoise) {
  auto make = [](const std::string& o) {
    return HeartPhantom(PhantomOptions::parse("size=48,phases=2," + o)).generate();
  };
  const PhaseSeries a = make("seed=7"), b = make("seed=7"), c = make("seed=8");
  const PhaseSeries clean = make("noise=0");
  const std::size_t n = a.phase(1).volume.voxelCount();
  long differ = 0;
  double sum = 0, sum2 = 0;
  for (int k = 0; k < 2; ++k)
    for (std::size_t i = 0; i < n; ++i) {
      ASSERT_EQ(a.phase(k).volume.data()[i], b.phase(k).volume.data()[i]);
      differ += a.phase(k).volume.data()[i] != c.phase(k).volume.data()[i];
      const double e = a.phase(k).volume.data()[i] - clean.phase(k).volume.data()[i];
      sum += e;
      sum2 += e * e;
    }
  EXPECT_GT(differ, static_cast<long>(0.9 * 2 * n));
  // Default noise is Gaussian with sigma 15 HU and zero mean.
  EXPECT_NEAR(std::sqrt(sum2 / (2 * n) - std::pow(sum / (2 * n), 2)), 15.0, 0.5);
  EXPECT_NEAR(sum / (2 * n), 0.0, 0.2);
  // Noise differs between phases too.
  long samePhases = 0;
  for (std::size_t i = 0; i < n; ++i)
    samePhases += a.phase(0).volume.data()[i] - clean.phase(0).volume.data()[i] ==
                  a.phase(1).volume.data()[i] - clean.phase(1).volume.data()[i];
  EXPECT_LT(samePhases, static_cast<long>(0.1 * n));
}

TEST(HeartPhantom, MotionFollowsTheCardiacCycle) {
  const PhantomTruth t = HeartPhantom(PhantomOptions::parse("phases=20")).truth();
  const auto& lv = t.chamberMl.at("LV");
  const auto& la = t.chamberMl.at("LA");
  const auto lvMin = std::min_element(lv.begin(), lv.end()) - lv.begin();
  const auto laMax = std::max_element(la.begin(), la.end()) - la.begin();
  EXPECT_EQ(std::max_element(lv.begin(), lv.end()) - lv.begin(), 0);  // end-diastole at 0 %
  EXPECT_GE(t.phasePercent[lvMin], 35.0);                             // end-systole
  EXPECT_LE(t.phasePercent[lvMin], 45.0);
  EXPECT_GE(t.phasePercent[laMax], 35.0);  // atria fill while the ventricles eject
  EXPECT_LE(t.phasePercent[laMax], 45.0);
  EXPECT_LT(la[0], 0.7 * la[laMax]);
  EXPECT_NEAR((lv[0] - lv[lvMin]) / lv[0], t.ejectionFraction, 1e-9);
  EXPECT_GT(lv[0], 100);  // an adult LV, ml
  EXPECT_LT(lv[0], 160);
}

TEST(HeartPhantom, TruthJsonCarriesTheGroundTruth) {
  const HeartPhantom phantom(PhantomOptions::parse("phantom:hr=60,phases=4,seed=3,size=64"));
  const auto j = nlohmann::json::parse(phantom.truth().toJson());
  EXPECT_EQ(j.at("phases"), 4);
  EXPECT_EQ(j.at("phase_percent"), (std::vector<double>{0, 25, 50, 75}));
  EXPECT_DOUBLE_EQ(j.at("rr_interval_ms").get<double>(), 1000.0);
  EXPECT_DOUBLE_EQ(j.at("heart_rate_bpm").get<double>(), 60.0);
  EXPECT_NEAR(j.at("ejection_fraction").get<double>(), 0.6, 1e-9);
  for (const char* c : {"LV", "RV", "LA", "RA"})
    EXPECT_EQ(j.at("chamber_volume_ml").at(c).size(), 4u);
  EXPECT_EQ(j.at("dimensions"), (std::vector<int>{64, 64, 64}));
  EXPECT_NEAR(j.at("spacing_mm")[2].get<double>(), 200.0 / 64, 1e-12);
  EXPECT_EQ(j.at("seed"), 3);
}

TEST(HeartPhantom, BadOptionsNameTheKey) {
  auto fails = [](const std::string& text, const std::string& key) {
    try {
      PhantomOptions::parse(text);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what()).find(key) != std::string::npos;
    }
    return false;
  };
  EXPECT_TRUE(fails("phases=0", "phases"));
  EXPECT_TRUE(fails("size=8", "size"));
  EXPECT_TRUE(fails("ef=0.9", "ef"));
  EXPECT_TRUE(fails("ef=20", "ef"));
  EXPECT_TRUE(fails("noise=-1", "noise"));
  EXPECT_TRUE(fails("hr=10", "hr"));
  EXPECT_TRUE(fails("hr=251", "hr"));
  EXPECT_TRUE(fails("hr=fast", "hr"));
  EXPECT_TRUE(fails("seed=-1", "seed"));
  EXPECT_TRUE(fails("dims=64x64", "dims"));
  EXPECT_TRUE(fails("dims=64x64x8", "dims"));
  EXPECT_TRUE(fails("spacing=0x1x1", "spacing"));
  EXPECT_TRUE(fails("size=64,dims=64x64x64", "dims"));
  EXPECT_TRUE(fails("colour=red", "colour"));
  EXPECT_TRUE(fails("size=2048,phases=10", "size"));  // 160 GiB
  EXPECT_NO_THROW(PhantomOptions::parse(""));
  const PhantomOptions o = PhantomOptions::parse("dims=160x160x100,spacing=0.39x0.39x0.75,ef=0.5");
  EXPECT_EQ(o.dimensions, (std::array<int, 3>{160, 160, 100}));
  EXPECT_DOUBLE_EQ(o.spacing[2], 0.75);
  EXPECT_DOUBLE_EQ(o.ejectionFraction, 0.5);
}
