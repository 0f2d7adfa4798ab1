// The real head CT shipped as sample data (InVesalius "Cranium", 256x256x108 int16 HU) through
// the MetaImage reader and the INPUT loader, and bit-exact through the other formats.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <unistd.h>

#include "io/volume/SeriesLoader.h"
#include "io/volume/VolumeFile.h"

namespace cardio {
namespace {

namespace fs = std::filesystem;

const std::string kCranium = std::string(CARDIO4D_SAMPLE_DIR) + "/cranium/cranium.mhd";

class RealCt : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(kCranium))
      GTEST_SKIP() << kCranium << " missing: run scripts/fetch-sample-data.sh";
  }
};

TEST_F(RealCt, CraniumGeometryAndHuRange) {
  const Volume v = VolumeFile::readVolume(kCranium);
  EXPECT_EQ(v.dimensions(), (std::array<int, 3>{256, 256, 108}));
  EXPECT_NEAR(v.spacing()[0], 0.957, 1e-3);
  EXPECT_NEAR(v.spacing()[1], 0.957, 1e-3);
  EXPECT_NEAR(v.spacing()[2], 1.5, 1e-3);
  // What the data holds (checked against the raw file): air at -1024, densest bone at 2986.
  const auto [lo, hi] = v.range();
  EXPECT_EQ(lo, -1024);
  EXPECT_EQ(hi, 2986);
}

TEST_F(RealCt, LoadsAsOnePhaseSeries) {
  const PhaseSeries s = loadSeries(kCranium);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s.phase(0).rrPercent, 0.0);
  EXPECT_EQ(s.geometry().dimensions[2], 108);
}

TEST_F(RealCt, RoundTripsBitExactThroughNrrdAndNifti) {
  const Volume v = VolumeFile::readVolume(kCranium);
  const fs::path dir =
      fs::temp_directory_path() / ("cardio4d_real_ct_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  for (const char* name : {"cranium.nrrd", "cranium.nii.gz"}) {
    const std::string path = (dir / name).string();
    VolumeFile::write(v, path);
    const Volume back = VolumeFile::readVolume(path);
    ASSERT_EQ(back.voxelCount(), v.voxelCount());
    std::size_t differing = 0;
    for (std::size_t i = 0; i < v.voxelCount(); ++i) differing += back.data()[i] != v.data()[i];
    EXPECT_EQ(differing, 0u) << name;
    EXPECT_TRUE(back.geometry().sameAs(v.geometry(), 1e-5)) << name;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace cardio
