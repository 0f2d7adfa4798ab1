// Float volumes with NaN and ±Inf (common outside the anatomy after resampling): by default the
// readers replace them by the lowest finite value and warn with the count; NanPolicy::Refuse
// (the commands' --nan refuse) keeps such a file out. On a small synthetic file and on nibabel's
// resampled_anat_moved.nii (skipped with a message when missing).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/volume/SeriesLoader.h"
#include "io/volume/VolumeFile.h"
#include "support/TempDir.h"

namespace cardio {
namespace {

namespace fs = std::filesystem;

const std::string kNibabel = std::string(CARDIO4D_SAMPLE_DIR) + "/nibabel/resampled_anat_moved.nii";

constexpr float kNan = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

// A 3x2x2 float MetaImage: two NaN, +Inf and -Inf among finite values whose lowest is -812.6.
std::string writeSynthetic(const TempDir& dir) {
  const std::vector<float> voxels{kNan,  40.2f, -812.6f, kInf, 100.0f, kNan,
                                  -kInf, 7.5f,  1200.0f, 0.0f, -3.4f,  55.0f};
  const std::string path = dir.file("holes.mha");
  std::ofstream out(path, std::ios::binary);
  out << "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\n"
         "DimSize = 3 2 2\nElementSpacing = 1 1 2\nElementType = MET_FLOAT\n"
         "ElementDataFile = LOCAL\n";
  out.write(reinterpret_cast<const char*>(voxels.data()),
            static_cast<std::streamsize>(voxels.size() * sizeof(float)));
  return path;
}

std::string refusal(const std::string& path) {
  try {
    VolumeFile::read(path, NanPolicy::Refuse);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(not refused)";
}

TEST(NanVoxels, ReplacedByTheLowestFiniteValueWithACountedWarning) {
  TempDir dir;
  const std::string path = writeSynthetic(dir);
  testing::internal::CaptureStderr();
  const Volume v = VolumeFile::readVolume(path);
  const std::string warning = testing::internal::GetCapturedStderr();
  const std::vector<int16_t> expected{-813, 40, -813, -813, 100, -813, -813, 8, 1200, 0, -3, 55};
  ASSERT_EQ(v.voxelCount(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_EQ(v.data()[i], expected[i]) << i;
  EXPECT_NE(warning.find("holes.mha"), std::string::npos) << warning;
  EXPECT_NE(warning.find("4 of 12 voxels"), std::string::npos) << warning;
  EXPECT_NE(warning.find("-812.6"), std::string::npos) << warning;
}

TEST(NanVoxels, RefuseKeepsTheFileOutNamingTheFirstVoxel) {
  TempDir dir;
  const std::string path = writeSynthetic(dir);
  const std::string message = refusal(path);
  EXPECT_NE(message.find("holes.mha"), std::string::npos) << message;
  EXPECT_NE(message.find("voxel (0, 0, 0)"), std::string::npos) << message;
  EXPECT_THROW(loadSeries(path, NanPolicy::Refuse), std::invalid_argument);
}

TEST(NanVoxels, FileWithoutAFiniteVoxelIsRefusedEitherWay) {
  TempDir dir;
  const std::vector<float> voxels(8, kNan);
  const std::string path = dir.file("void.nrrd");
  std::ofstream(path, std::ios::binary)
      << "NRRD0004\ntype: float\ndimension: 3\nsizes: 2 2 2\nendian: little\nencoding: raw\n\n"
      << std::string(reinterpret_cast<const char*>(voxels.data()), voxels.size() * sizeof(float));
  try {
    VolumeFile::read(path);
    FAIL() << "an all-NaN file was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("every voxel is NaN"), std::string::npos) << e.what();
  }
}

// 153 of the 1071 voxels are NaN; the finite ones run from 409.30 to 13360.96 (counted from the
// file's bytes independently of our readers).
TEST(NanVoxels, NibabelResampledFileLoads) {
  if (!fs::exists(kNibabel))
    GTEST_SKIP() << kNibabel << " missing: run scripts/fetch-sample-data.sh";
  testing::internal::CaptureStderr();
  const PhaseSeries s = loadSeries(kNibabel);
  const std::string warning = testing::internal::GetCapturedStderr();
  EXPECT_NE(warning.find("153 of 1071 voxels"), std::string::npos) << warning;
  const Volume& v = s.phase(0).volume;
  std::size_t atLowest = 0;
  for (std::size_t i = 0; i < v.voxelCount(); ++i) atLowest += v.data()[i] == 409;
  EXPECT_EQ(atLowest, 153u + 1u);  // the replaced voxels and the one that held 409.30
  EXPECT_EQ(v.range(), (std::pair<int16_t, int16_t>{409, 13361}));
  EXPECT_NE(refusal(kNibabel).find("NaN"), std::string::npos);
}

}  // namespace
}  // namespace cardio
