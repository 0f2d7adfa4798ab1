// `cardio4d mpr` as a user runs it: the --json statistics of an axial slice through voxel
// centres are the statistics of that voxel layer, the MetaImage holds those voxels as float with
// the plane's geometry, the GPU path gives the same, and bad input exits with status 2.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>

#include "core/Volume.h"
#include "io/volume/MetaImageFile.h"
#include "support/CliRun.h"
#include "support/TempDir.h"

namespace {

using cardio::cardio4d;
using cardio::CliRun;
using cardio::slurp;
using cardio::TempDir;
using nlohmann::json;

class CliMpr : public ::testing::Test {
 protected:
  void SetUp() override {
    cardio::VolumeGeometry g;
    g.dimensions = {21, 17, 9};
    g.spacing = {0.8, 0.8, 2.0};
    g.origin = {-40.0, 12.0, 300.0};
    volume_ = cardio::Volume(g);
    std::mt19937 rng(7);
    std::uniform_int_distribution<int> hu(-1000, 1500);
    for (std::size_t i = 0; i < volume_.voxelCount(); ++i)
      volume_.data()[i] = static_cast<int16_t>(hu(rng));
    input_ = dir_.file("volume.mha");
    cardio::MetaImageFile::write(volume_, input_, false);
  }
  // The axial plane through voxel layer k, one pixel per voxel.
  std::string axialThrough(int k) const {
    const auto c = volume_.geometry().voxelToWorld({10, 8, double(k)});
    std::ostringstream s;
    s.precision(17);
    s << "--plane axial --at " << c[0] << "," << c[1] << "," << c[2]
      << " --size 21x17 --spacing 0.8";
    return s.str();
  }

  TempDir dir_;
  cardio::Volume volume_;
  std::string input_;
};

TEST_F(CliMpr, JsonStatisticsAreThoseOfTheVoxelLayer) {
  const int k = 4;
  double sum = 0, sum2 = 0, lo = 1e9, hi = -1e9;
  for (int j = 0; j < 17; ++j)
    for (int i = 0; i < 21; ++i) {
      const double v = volume_.at(i, j, k);
      sum += v;
      sum2 += v * v;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  const double n = 21 * 17, mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  for (const char* path : {"", " --gpu"}) {
    const CliRun run = cardio4d("mpr '" + input_ + "' " + axialThrough(k) + " --out '" +
                                    dir_.file("slice.png") + "' --json" + path,
                                dir_);
    ASSERT_EQ(run.status, 0) << run.err;
    const json j = json::parse(run.out);
    EXPECT_EQ(j["hu"]["pixels_inside"].get<int>(), 21 * 17);
    EXPECT_NEAR(j["hu"]["mean"].get<double>(), mean, 1e-6);
    EXPECT_NEAR(j["hu"]["sd"].get<double>(), sd, 1e-6);
    EXPECT_EQ(j["hu"]["min"].get<double>(), lo);
    EXPECT_EQ(j["hu"]["max"].get<double>(), hi);
    EXPECT_EQ(j["plane"]["normal"], json({0.0, 0.0, -1.0}));
  }
}

TEST_F(CliMpr, MetaImageHoldsFloatHuWithThePlanesGeometry) {
  const int k = 6;
  const std::string out = dir_.file("slice.mha");
  const CliRun run =
      cardio4d("mpr '" + input_ + "' " + axialThrough(k) + " --out '" + out + "'", dir_);
  ASSERT_EQ(run.status, 0) << run.err;
  const std::string file = slurp(out);
  const auto end = file.find("ElementDataFile = LOCAL\n");
  ASSERT_NE(end, std::string::npos);
  const std::string header = file.substr(0, end);
  EXPECT_NE(header.find("ElementType = MET_FLOAT"), std::string::npos);
  EXPECT_NE(header.find("DimSize = 21 17 1"), std::string::npos);
  // Columns right (+L), up (anterior, -P), normal (-S).
  EXPECT_NE(header.find("TransformMatrix = 1 0 0 0 -1 0 0 0 -1"), std::string::npos) << header;
  // Pixel (0, 0) is the bottom-left one: voxel (0, 16, k).
  const auto p00 = volume_.geometry().voxelToWorld({0, 16, double(k)});
  std::istringstream offset(header.substr(header.find("Offset = ") + 9));
  double o[3];
  offset >> o[0] >> o[1] >> o[2];
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(o[c], p00[c], 1e-9);
  const std::size_t data = end + std::strlen("ElementDataFile = LOCAL\n");
  ASSERT_EQ(file.size() - data, 21u * 17u * sizeof(float));
  for (int y = 0; y < 17; ++y)
    for (int x = 0; x < 21; ++x) {
      float v;
      std::memcpy(&v, file.data() + data + sizeof(float) * (y * 21 + x), sizeof v);
      ASSERT_EQ(v, float(volume_.at(x, 16 - y, k)));
    }
}

TEST_F(CliMpr, BadInputExitsWithStatus2) {
  const std::string in = "mpr '" + input_ + "' ";
  const std::string png = " --out '" + dir_.file("x.png") + "'";
  for (const std::string& bad :
       {in + "--plane diagonal" + png, in + "--plane 0,0,0" + png, in + "--plane 1,2" + png,
        in + "--plane 1,x,2" + png, in + "--at 1,2" + png, in + "--size 0x5" + png,
        in + "--mode mip" + png, in + "--slab 5 --mode max" + png, in + "--interp cubic" + png,
        in + "--phase 3" + png, in + "--phase 0 --time 0.5" + png, in + "--time 1.5" + png,
        in + "--out '" + dir_.file("x.jpg") + "'", in + "--window 0,40" + png,
        std::string("mpr '") + dir_.file("missing.mha") + "'" + png}) {
    const CliRun run = cardio4d(bad, dir_);
    EXPECT_EQ(run.status, 2) << bad;
    EXPECT_FALSE(run.err.empty()) << bad;
  }
  const CliRun run = cardio4d(in + "--plane 0,0,0" + png, dir_);
  EXPECT_NE(run.err.find("normal is zero"), std::string::npos) << run.err;
}

}  // namespace
