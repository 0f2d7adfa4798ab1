// Orientation of the real sample data in LPS (x to the patient's left, y posterior, z superior),
// measured on anatomy through the readers, so a mirrored conversion or reader fails here
// (docs/ORIENTATION.md). Each test skips with a message when its sample is missing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/volume/VolumeFile.h"
#include "support/TempDir.h"

namespace cardio {
namespace {

namespace fs = std::filesystem;

const std::string kCranium = std::string(CARDIO4D_SAMPLE_DIR) + "/cranium/cranium.mhd";
const std::string kNibabel = std::string(CARDIO4D_SAMPLE_DIR) + "/nibabel/resampled_anat_moved.nii";

using VoxelTest = std::function<bool(int i, int j, int k)>;

// LPS centroid (mm) of the voxels `pick` selects, and their count.
std::pair<Vec3, std::size_t> centroid(const Volume& v, const VoxelTest& pick) {
  const auto& d = v.dimensions();
  Vec3 sum{0, 0, 0};
  std::size_t n = 0;
  for (int k = 0; k < d[2]; ++k)
    for (int j = 0; j < d[1]; ++j)
      for (int i = 0; i < d[0]; ++i)
        if (pick(i, j, k)) {
          const Vec3 p = v.geometry().voxelToWorld({double(i), double(j), double(k)});
          for (int a = 0; a < 3; ++a) sum[a] += p[a];
          ++n;
        }
  for (double& s : sum) s /= std::max<std::size_t>(n, 1);
  return {sum, n};
}

// For every voxel, whether a bone voxel lies within `reach` voxels on both sides along axis
// `axis` (0 or 1) of its slice: two sweeps per line with the distance to the last bone seen.
std::vector<bool> boneOnBothSides(const Volume& v, int axis, int reach, int boneHu) {
  const auto& d = v.dimensions();
  std::vector<int> before(v.voxelCount()), after(v.voxelCount());
  const int len = d[axis], lines = d[1 - axis];
  for (int k = 0; k < d[2]; ++k)
    for (int l = 0; l < lines; ++l) {
      auto at = [&](int t) { return axis == 0 ? v.index(t, l, k) : v.index(l, t, k); };
      int last = -1000000;
      for (int t = 0; t < len; ++t) {
        if (v.data()[at(t)] > boneHu) last = t;
        before[at(t)] = t - last;
      }
      last = 1000000;
      for (int t = len - 1; t >= 0; --t) {
        if (v.data()[at(t)] > boneHu) last = t;
        after[at(t)] = last - t;
      }
    }
  std::vector<bool> both(v.voxelCount());
  for (std::size_t n = 0; n < both.size(); ++n) both[n] = before[n] <= reach && after[n] <= reach;
  return both;
}

class CraniumOrientation : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (fs::exists(kCranium)) head = new Volume(VolumeFile::readVolume(kCranium));
  }
  static void TearDownTestSuite() {
    delete head;
    head = nullptr;
  }
  void SetUp() override {
    if (!head) GTEST_SKIP() << kCranium << " missing: run scripts/fetch-sample-data.sh";
  }
  static Volume* head;
};
Volume* CraniumOrientation::head = nullptr;

// The air-filled paranasal sinuses and nasal cavity (air with bone close on all four sides in
// the axial plane) are anterior; the carbon head holder (dense, lateral beyond the skull, where
// only the holder's arc reaches) is posterior in a supine scan; the skull lies between them.
TEST_F(CraniumOrientation, SinusesAnteriorHeadHolderPosterior) {
  const Volume& v = *head;
  const int reach = static_cast<int>(std::lround(20.0 / v.spacing()[0]));  // 20 mm
  const std::vector<bool> alongX = boneOnBothSides(v, 0, reach, 300);
  const std::vector<bool> alongY = boneOnBothSides(v, 1, reach, 300);
  const auto [sinus, sinusCount] = centroid(v, [&](int i, int j, int k) {
    const std::size_t n = v.index(i, j, k);
    return v.data()[n] < -500 && alongX[n] && alongY[n];
  });
  const double midX = 0.5 * (v.dimensions()[0] - 1) * v.spacing()[0];
  const auto [holder, holderCount] = centroid(v, [&](int i, int j, int k) {
    return v.at(i, j, k) > 200 && std::abs(i * v.spacing()[0] - midX) > 90.0;
  });
  const auto [skull, boneCount] =
      centroid(v, [&](int i, int j, int k) { return v.at(i, j, k) > 300; });
  ASSERT_GT(sinusCount, 5000u);
  ASSERT_GT(holderCount, 1000u);
  std::printf("LPS y, z (mm): sinuses %.1f, %.1f; bone %.1f, %.1f; holder %.1f\n", sinus[1],
              sinus[2], skull[1], skull[2], holder[1]);
  EXPECT_LT(sinus[1] + 25.0, skull[1]);   // anterior: lower y
  EXPECT_GT(holder[1], skull[1] + 20.0);  // posterior: higher y
  // The sinuses sit below the skull's centre (superior is +z: the vault is above the face).
  EXPECT_LT(sinus[2] + 20.0, skull[2]);
}

// The skull narrows to its vertex: cross-sections shrink towards +z, never towards -z.
TEST_F(CraniumOrientation, VaultNarrowsTowardsSuperior) {
  const Volume& v = *head;
  const auto& d = v.dimensions();
  std::vector<std::size_t> area(d[2], 0);
  for (int k = 0; k < d[2]; ++k)
    for (int j = 0; j < d[1]; ++j)
      for (int i = 0; i < d[0]; ++i) area[k] += v.at(i, j, k) > -300;
  const std::size_t widest = *std::max_element(area.begin(), area.end());
  const int tenth = d[2] / 10;
  double top = 0, bottom = 0;
  for (int t = 0; t < tenth; ++t) {
    top += area[d[2] - 1 - t];
    bottom += area[t];
  }
  top /= tenth;
  bottom /= tenth;
  std::printf("tissue voxels per slice: widest %zu, lowest tenth %.0f, highest tenth %.0f\n",
              widest, bottom, top);
  // With k superior (direction +z) the highest slices cap the vault.
  ASSERT_GT(v.geometry().direction[2][2], 0.0);
  EXPECT_LT(top, 0.4 * widest);
  EXPECT_GT(bottom, 0.8 * widest);
}

// nibabel's resampled_anat_moved.nii: sform = qform = diag(-4, 4, 8) with translation
// (32, -40, 0) in RAS and qfac = -1 (values read from the header bytes, as nibabel reports
// its affine). In LPS that is x = 4 i - 32, y = -4 j + 40, z = 8 k, with voxels in file order.
TEST(NiftiOrientation, NibabelAffineInLps) {
  if (!fs::exists(kNibabel))
    GTEST_SKIP() << kNibabel << " missing: run scripts/fetch-sample-data.sh";
  const Volume v = VolumeFile::readVolume(kNibabel);
  const VolumeGeometry& g = v.geometry();
  EXPECT_EQ(g.dimensions, (std::array<int, 3>{17, 21, 3}));
  const Vec3 ijk{5, 7, 2};
  const Vec3 world = g.voxelToWorld(ijk);
  EXPECT_NEAR(world[0], 4 * 5 - 32, 1e-4);
  EXPECT_NEAR(world[1], -4 * 7 + 40, 1e-4);
  EXPECT_NEAR(world[2], 8 * 2, 1e-4);
  // File voxel 24 (i = 7, j = 1, k = 0) holds 12297.8 (big-endian float32 at byte 352 + 96).
  EXPECT_EQ(v.at(7, 1, 0), 12298);
}

void expectWorld(const VolumeGeometry& g, const Vec3& ijk, const Vec3& lps) {
  const Vec3 p = g.voxelToWorld(ijk);
  for (int a = 0; a < 3; ++a)
    EXPECT_NEAR(p[a], lps[a], 1e-9)
        << "voxel (" << ijk[0] << ", " << ijk[1] << ", " << ijk[2] << ") axis " << a;
}

// MetaImage's TransformMatrix as ITK reads it (MetaImageIO: the direction of axis i is the i-th
// group of three numbers), Offset the LPS position of voxel (0, 0, 0).
TEST(MetaImageOrientation, TransformMatrixGroupsAreAxisDirections) {
  TempDir dir;
  const std::string path = dir.file("turned.mha");
  std::ofstream(path, std::ios::binary)
      << "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\n"
         "TransformMatrix = 0 1 0 -1 0 0 0 0 1\nOffset = 10 20 30\nElementSpacing = 2 3 4\n"
         "DimSize = 2 2 2\nElementType = MET_SHORT\nElementDataFile = LOCAL\n"
      << std::string(16, '\0');
  const VolumeGeometry g = VolumeFile::readVolume(path).geometry();
  expectWorld(g, {1, 0, 0}, {10, 22, 30});  // i runs posterior
  expectWorld(g, {0, 1, 0}, {7, 20, 30});   // j runs to the patient's right
  expectWorld(g, {0, 0, 1}, {10, 20, 34});
}

// NRRD space directions in RAS are negated in x and y to give LPS, the origin too.
TEST(NrrdOrientation, RasSpaceDirectionsBecomeLps) {
  TempDir dir;
  const std::string path = dir.file("ras.nrrd");
  std::ofstream(path, std::ios::binary)
      << "NRRD0004\ntype: short\ndimension: 3\nspace: right-anterior-superior\nsizes: 2 2 2\n"
         "space directions: (-2,0,0) (0,0,3) (0,4,0)\nspace origin: (10,20,30)\n"
         "endian: little\nencoding: raw\n\n"
      << std::string(16, '\0');
  const VolumeGeometry g = VolumeFile::readVolume(path).geometry();
  expectWorld(g, {0, 0, 0}, {-10, -20, 30});
  expectWorld(g, {1, 0, 0}, {-8, -20, 30});  // RAS -x (towards the left) is LPS +x
  expectWorld(g, {0, 1, 0}, {-10, -20, 33});
  expectWorld(g, {0, 0, 1}, {-10, -24, 30});  // RAS +y (anterior) is LPS -y
}

TEST(NrrdOrientation, LeftHandedSpaceIsRefused) {
  TempDir dir;
  const std::string path = dir.file("mirror.nrrd");
  std::ofstream(path, std::ios::binary)
      << "NRRD0004\ntype: short\ndimension: 3\nspace: 3D-left-handed\nsizes: 2 2 2\n"
         "space directions: (1,0,0) (0,1,0) (0,0,1)\nendian: little\nencoding: raw\n\n"
      << std::string(16, '\0');
  try {
    VolumeFile::read(path);
    FAIL() << "a left-handed NRRD space was read";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("mirror.nrrd"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("left-handed"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace cardio
