// Volume files: bit-exact round trips through every format with anisotropic spacing and oblique
// or mirrored directions, NIfTI conventions checked against hand-written headers, and every kind
// of bad input refused with a message naming the file.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <tuple>
#include <unistd.h>

#include "support/TempDir.h"
#include "io/volume/VolumeFile.h"

namespace cardio {
namespace {

namespace fs = std::filesystem;

Mat3 rotation(double aboutZ, double aboutX) {
  const double cz = std::cos(aboutZ), sz = std::sin(aboutZ), cx = std::cos(aboutX),
               sx = std::sin(aboutX);
  // Rz * Rx
  return Mat3{{{cz, -sz * cx, sz * sx}, {sz, cz * cx, -cz * sx}, {0, sx, cx}}};
}

enum class Orientation { Identity, Oblique, Mirrored };

VolumeGeometry testGeometry(Orientation orientation) {
  VolumeGeometry g;
  g.dimensions = {7, 5, 4};
  g.spacing = {0.7, 0.9, 1.25};
  g.origin = {-12.5, 30.3, 101.7};
  if (orientation == Orientation::Oblique) g.direction = rotation(0.5236, 0.3491);
  if (orientation == Orientation::Mirrored) {
    g.direction = rotation(0.3, 0.0);
    for (int r = 0; r < 3; ++r) g.direction[r][2] = -g.direction[r][2];  // det = -1
  }
  return g;
}

// Every int16 value is fair game, the extremes included.
Volume patterned(const VolumeGeometry& g, unsigned seed) {
  Volume v(g);
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> value(-32768, 32767);
  for (std::size_t i = 0; i < v.voxelCount(); ++i) v.data()[i] = static_cast<int16_t>(value(rng));
  v.data()[0] = -32768;
  v.data()[1] = 32767;
  return v;
}

void expectSameGeometry(const VolumeGeometry& a, const VolumeGeometry& b, double tolerance) {
  EXPECT_EQ(a.dimensions, b.dimensions);
  for (int r = 0; r < 3; ++r) {
    EXPECT_NEAR(a.spacing[r], b.spacing[r], tolerance) << "spacing " << r;
    EXPECT_NEAR(a.origin[r], b.origin[r], tolerance) << "origin " << r;
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(a.direction[r][c], b.direction[r][c], tolerance) << "direction " << r << c;
  }
}

void expectSameVoxels(const Volume& a, const Volume& b) {
  ASSERT_EQ(a.voxelCount(), b.voxelCount());
  for (std::size_t i = 0; i < a.voxelCount(); ++i)
    ASSERT_EQ(a.data()[i], b.data()[i]) << "first differing voxel " << i;
}

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no std::invalid_argument thrown)";
}

std::string readError(const std::string& path, NanPolicy nan = NanPolicy::Replace) {
  return errorOf([&] { VolumeFile::read(path, nan); });
}

void writeBytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary)
      .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

template <typename T>
std::string bytesOf(const std::vector<T>& values) {
  return std::string(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
}

// ---------------------------------------------------------------------------------------------

class VolumeRoundTrip : public ::testing::TestWithParam<std::tuple<std::string, Orientation>> {};

TEST_P(VolumeRoundTrip, VoxelsBitExactGeometryExact) {
  const auto [extension, orientation] = GetParam();
  TempDir dir;
  const Volume original = patterned(testGeometry(orientation), 7);
  const std::string path = dir.file("volume." + extension);
  VolumeFile::write(original, path);
  const Volume back = VolumeFile::readVolume(path);
  expectSameVoxels(original, back);
  expectSameGeometry(original.geometry(), back.geometry(), 1e-5);
}

std::string roundTripName(
    const ::testing::TestParamInfo<std::tuple<std::string, Orientation>>& info) {
  std::string name = std::get<0>(info.param);
  name.erase(std::remove(name.begin(), name.end(), '.'), name.end());
  static const char* const orientations[] = {"Identity", "Oblique", "Mirrored"};
  return name + "_" + orientations[static_cast<int>(std::get<1>(info.param))];
}

INSTANTIATE_TEST_SUITE_P(
    AllFormats, VolumeRoundTrip,
    ::testing::Combine(::testing::Values("mha", "mhd", "nrrd", "nii", "nii.gz"),
                       ::testing::Values(Orientation::Identity, Orientation::Oblique,
                                         Orientation::Mirrored)),
    roundTripName);

// MetaImage stores spacing and direction apart, at 17 digits: exact. NRRD stores their
// product (space directions), so reading divides by its length: exact to double rounding.
TEST(VolumeFile, MetaImageAndNrrdKeepGeometryToDoublePrecision) {
  TempDir dir;
  const Volume original = patterned(testGeometry(Orientation::Oblique), 3);
  for (const char* name : {"a.mha", "a.mhd", "a.nrrd"}) {
    VolumeFile::write(original, dir.file(name));
    const double tolerance = std::string(name) == "a.nrrd" ? 1e-12 : 0.0;
    expectSameGeometry(original.geometry(), VolumeFile::readVolume(dir.file(name)).geometry(),
                       tolerance);
  }
}

TEST(VolumeFile, DetachedMetaImageWritesHeaderAndRaw) {
  TempDir dir;
  const Volume original = patterned(testGeometry(Orientation::Identity), 5);
  VolumeFile::write(original, dir.file("ct.mhd"));
  EXPECT_EQ(fs::file_size(dir.file("ct.raw")), original.voxelCount() * 2);
  std::ifstream header(dir.file("ct.mhd"));
  const std::string text((std::istreambuf_iterator<char>(header)), {});
  EXPECT_NE(text.find("ElementDataFile = ct.raw"), std::string::npos) << text;
}

TEST(VolumeFile, FormatsFromExtension) {
  EXPECT_EQ(VolumeFile::formatOf("/x/A.MHA"), VolumeFormat::MetaImage);
  EXPECT_EQ(VolumeFile::formatOf("b.nii.gz"), VolumeFormat::NiftiGz);
  EXPECT_EQ(VolumeFile::parseFormat("nrrd"), VolumeFormat::Nrrd);
  EXPECT_FALSE(VolumeFile::hasVolumeExtension("folder"));
  EXPECT_NE(errorOf([] { VolumeFile::formatOf("scan.png"); }).find("scan.png"), std::string::npos);
}

// ---------------------------------------------------------------------------------------------
// NIfTI conventions against headers written by hand (not by our own writer).

struct NiftiHeader {
  std::array<int16_t, 8> dim{3, 1, 1, 1, 1, 1, 1, 1};
  int16_t datatype = 4, bitpix = 16;
  std::array<float, 8> pixdim{1, 1, 1, 1, 1, 1, 1, 1};
  float sclSlope = 0, sclInter = 0;
  int16_t qformCode = 0, sformCode = 0;
  std::array<float, 6> quaternAndOffset{0, 0, 0, 0, 0, 0};

  std::string bytes() const {
    std::string h(352, '\0');
    auto put = [&](std::size_t at, const auto& v) { std::memcpy(&h[at], &v, sizeof v); };
    put(0, int32_t{348});
    put(40, dim);
    put(70, datatype);
    put(72, bitpix);
    put(76, pixdim);
    put(108, 352.0f);
    put(112, sclSlope);
    put(116, sclInter);
    put(252, qformCode);
    put(254, sformCode);
    put(256, quaternAndOffset);
    std::memcpy(&h[344], "n+1\0", 4);
    return h;
  }
};

TEST(VolumeFile, NiftiQfacMinusOneKeepsFileOrderAndGeometry) {
  TempDir dir;
  NiftiHeader h;
  h.dim = {3, 3, 2, 4, 1, 1, 1, 1};
  h.pixdim = {-1, 0.5f, 0.75f, 2.0f, 1, 1, 1, 1};  // qfac = -1: a left-handed (i,j,k)
  h.qformCode = 1;
  h.quaternAndOffset = {0, 0, 0, 10, 20, 30};  // no rotation; offset in RAS
  std::vector<int16_t> voxels(24);
  for (int i = 0; i < 24; ++i) voxels[i] = static_cast<int16_t>(i);
  writeBytes(dir.file("qfac.nii"), h.bytes() + bytesOf(voxels));

  const Volume v = VolumeFile::readVolume(dir.file("qfac.nii"));
  for (int i = 0; i < 24; ++i) ASSERT_EQ(v.data()[i], i) << "voxel order is the file's";
  // RAS (0.5 i + 10, 0.75 j + 20, 30 - 2 k) is LPS (-10 - 0.5 i, -20 - 0.75 j, 30 - 2 k).
  const Vec3 p = v.geometry().voxelToWorld({2, 1, 3});
  EXPECT_NEAR(p[0], -11.0, 1e-6);
  EXPECT_NEAR(p[1], -20.75, 1e-6);
  EXPECT_NEAR(p[2], 24.0, 1e-6);
  EXPECT_NEAR(v.geometry().spacing[2], 2.0, 1e-6);
}

TEST(VolumeFile, NiftiRescaleSlopeGivesHounsfieldUnits) {
  TempDir dir;
  NiftiHeader h;
  h.dim = {3, 2, 2, 1, 1, 1, 1, 1};
  h.sclSlope = 2;
  h.sclInter = -1024;
  writeBytes(dir.file("scaled.nii"), h.bytes() + bytesOf(std::vector<int16_t>{0, 1, 512, 2000}));
  const Volume v = VolumeFile::readVolume(dir.file("scaled.nii"));
  EXPECT_EQ(v.data()[0], -1024);
  EXPECT_EQ(v.data()[1], -1022);
  EXPECT_EQ(v.data()[2], 0);
  EXPECT_EQ(v.data()[3], 2976);
}

// A zlib stream of one stored (uncompressed) deflate block: what MetaImage's CompressedData
// holds, built by hand so the test needs no zlib.
std::string zlibStored(const std::string& data) {
  std::uint32_t a = 1, b = 0;
  for (unsigned char c : data) {
    a = (a + c) % 65521;
    b = (b + a) % 65521;
  }
  const std::uint32_t adler = (b << 16) | a;
  const auto n = static_cast<std::uint16_t>(data.size());
  std::string z = {'\x78', '\x01', '\x01'};
  z += {static_cast<char>(n & 0xff), static_cast<char>(n >> 8), static_cast<char>(~n & 0xff),
        static_cast<char>((~n >> 8) & 0xff)};
  z += data;
  for (int shift = 24; shift >= 0; shift -= 8) z += static_cast<char>((adler >> shift) & 0xff);
  return z;
}

TEST(VolumeFile, CompressedMetaImageReadsThroughVtk) {
  TempDir dir;
  const std::vector<int16_t> voxels{-1024, -500, 0, 1, 40, 300, 1200, 3000};
  const std::string z = zlibStored(bytesOf(voxels));
  writeBytes(dir.file("z.mha"),
             "ObjectType = Image\nNDims = 3\nBinaryData = True\n"
             "CompressedData = True\nCompressedDataSize = " +
                 std::to_string(z.size()) +
                 "\nDimSize = 2 2 2\nElementType = MET_SHORT\n"
                 "ElementDataFile = LOCAL\n" +
                 z);
  const Volume v = VolumeFile::readVolume(dir.file("z.mha"));
  for (std::size_t i = 0; i < voxels.size(); ++i) EXPECT_EQ(v.data()[i], voxels[i]) << i;

  // MetaIO itself only prints "Uncompress failed" and returns zeros; we refuse.
  writeBytes(dir.file("zbad.mha"),
             "ObjectType = Image\nNDims = 3\nCompressedData = True\n"
             "DimSize = 2 2 2\nElementType = MET_SHORT\n"
             "ElementDataFile = LOCAL\n" +
                 std::string(40, 'x'));
  const std::string message = readError(dir.file("zbad.mha"));
  EXPECT_NE(message.find("zbad.mha"), std::string::npos) << message;
  EXPECT_NE(message.find("corrupt compressed data"), std::string::npos) << message;
}

// ---------------------------------------------------------------------------------------------
// Bad input: std::invalid_argument naming the file and the problem.

std::string metaHeader(const std::string& dims, const std::string& type,
                       const std::string& extra = "") {
  return "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\n"
         "DimSize = " +
         dims + "\nElementSpacing = 1 1 1\n" + extra + "ElementType = " + type +
         "\nElementDataFile = LOCAL\n";
}

TEST(VolumeFileErrors, MissingFile) {
  TempDir dir;
  for (const char* name : {"absent.mha", "absent.nrrd", "absent.nii.gz"}) {
    const std::string message = readError(dir.file(name));
    EXPECT_NE(message.find(name), std::string::npos) << message;
    EXPECT_NE(message.find("no such file"), std::string::npos) << message;
  }
}

TEST(VolumeFileErrors, TruncatedMetaImageRaw) {
  TempDir dir;
  VolumeFile::write(patterned(testGeometry(Orientation::Identity), 1), dir.file("cut.mhd"));
  fs::resize_file(dir.file("cut.raw"), 100);
  const std::string message = readError(dir.file("cut.mhd"));
  EXPECT_NE(message.find("cut.raw"), std::string::npos) << message;
  EXPECT_NE(message.find("truncated"), std::string::npos) << message;
  EXPECT_NE(message.find("280 bytes"), std::string::npos) << message;  // 7x5x4 x 2 bytes
}

TEST(VolumeFileErrors, TruncatedAttachedFiles) {
  TempDir dir;
  const Volume v = patterned(testGeometry(Orientation::Oblique), 1);
  for (const char* name : {"cut.mha", "cut.nrrd", "cut.nii"}) {
    VolumeFile::write(v, dir.file(name));
    fs::resize_file(dir.file(name), fs::file_size(dir.file(name)) - 3);
    const std::string message = readError(dir.file(name));
    EXPECT_NE(message.find(name), std::string::npos) << message;
    EXPECT_NE(message.find("truncated"), std::string::npos) << message;
  }
}

TEST(VolumeFileErrors, TruncatedGzipNifti) {
  TempDir dir;
  VolumeFile::write(patterned(testGeometry(Orientation::Identity), 1), dir.file("cut.nii.gz"));
  fs::resize_file(dir.file("cut.nii.gz"), fs::file_size(dir.file("cut.nii.gz")) / 2);
  const std::string message = readError(dir.file("cut.nii.gz"));
  EXPECT_NE(message.find("cut.nii.gz"), std::string::npos) << message;
  EXPECT_NE(message.find("truncated"), std::string::npos) << message;
}

TEST(VolumeFileErrors, ImpossibleDimensions) {
  TempDir dir;
  writeBytes(dir.file("dims.mha"), metaHeader("-5 0 3", "MET_SHORT") + std::string(64, '\0'));
  std::string message = readError(dir.file("dims.mha"));
  EXPECT_NE(message.find("dims.mha"), std::string::npos) << message;
  EXPECT_NE(message.find("impossible dimensions"), std::string::npos) << message;

  writeBytes(dir.file("dims.nrrd"),
             "NRRD0004\ntype: short\ndimension: 3\nsizes: 4 0 2\n"
             "encoding: raw\n\n" +
                 std::string(64, '\0'));
  message = readError(dir.file("dims.nrrd"));
  EXPECT_NE(message.find("dims.nrrd"), std::string::npos) << message;
  EXPECT_NE(message.find("impossible dimensions"), std::string::npos) << message;
}

TEST(VolumeFileErrors, NanInFloatVolumeIsRefusedNamingTheVoxelWithNanRefuse) {
  TempDir dir;
  std::vector<float> voxels(3 * 4 * 2, 40.0f);
  voxels[(0 * 4 + 2) * 3 + 1] = std::numeric_limits<float>::quiet_NaN();  // voxel (1, 2, 0)
  writeBytes(dir.file("nan.mha"), metaHeader("3 4 2", "MET_FLOAT") + bytesOf(voxels));
  const std::string message = readError(dir.file("nan.mha"), NanPolicy::Refuse);
  EXPECT_NE(message.find("nan.mha"), std::string::npos) << message;
  EXPECT_NE(message.find("voxel (1, 2, 0)"), std::string::npos) << message;
  EXPECT_NE(message.find("NaN"), std::string::npos) << message;
  EXPECT_NE(message.find("--nan refuse"), std::string::npos) << message;
}

TEST(VolumeFileErrors, InfinityInFloatNrrdIsRefusedWithNanRefuse) {
  TempDir dir;
  std::vector<float> voxels(8, 0.0f);
  voxels[7] = std::numeric_limits<float>::infinity();
  writeBytes(dir.file("inf.nrrd"),
             "NRRD0004\ntype: float\ndimension: 3\nsizes: 2 2 2\n"
             "endian: little\nencoding: raw\n\n" +
                 bytesOf(voxels));
  const std::string message = readError(dir.file("inf.nrrd"), NanPolicy::Refuse);
  EXPECT_NE(message.find("inf.nrrd"), std::string::npos) << message;
  EXPECT_NE(message.find("voxel (1, 1, 1)"), std::string::npos) << message;
}

TEST(VolumeFileErrors, UnsupportedMetaImageTypes) {
  TempDir dir;
  struct Case {
    const char* file;
    std::string header;
    const char* reason;
  };
  const Case cases[] = {
      {"vector.mha", metaHeader("2 2 2", "MET_DOUBLE_ARRAY", "ElementNumberOfChannels = 3\n"),
       "MET_DOUBLE_ARRAY"},
      {"rgb.mha", metaHeader("2 2 2", "MET_UCHAR", "ElementNumberOfChannels = 3\n"),
       "ElementNumberOfChannels"},
      {"wide.mha", metaHeader("2 2 2", "MET_LONG_LONG"), "64-bit"},
      {"four.mha",
       "ObjectType = Image\nNDims = 4\nDimSize = 2 2 2 2\nElementType = MET_SHORT\n"
       "ElementDataFile = LOCAL\n",
       "NDims"}};
  for (const Case& c : cases) {
    writeBytes(dir.file(c.file), c.header + std::string(8 * 8 * 3, '\0'));
    const std::string message = readError(dir.file(c.file));
    EXPECT_NE(message.find(c.file), std::string::npos) << message;
    EXPECT_NE(message.find(c.reason), std::string::npos) << message;
  }
}

TEST(VolumeFileErrors, ValuesOutsideInt16AreRefused) {
  TempDir dir;
  writeBytes(dir.file("big.mha"),
             metaHeader("2 1 1", "MET_INT") + bytesOf(std::vector<int32_t>{0, 40000}));
  const std::string message = readError(dir.file("big.mha"));
  EXPECT_NE(message.find("big.mha"), std::string::npos) << message;
  EXPECT_NE(message.find("does not fit int16"), std::string::npos) << message;
}

TEST(VolumeFileErrors, UnsupportedNrrd) {
  TempDir dir;
  const std::string common = "dimension: 4\nsizes: 3 2 2 2\nendian: little\nencoding: raw\n";
  struct Case {
    const char* file;
    std::string header;
    const char* reason;
  };
  const Case cases[] = {
      {"wide.nrrd", "NRRD0004\ntype: int64\ndimension: 3\nsizes: 2 2 2\nencoding: raw\n\n",
       "64-bit"},
      {"rgb.nrrd", "NRRD0004\ntype: uchar\n" + common + "kinds: RGB-color domain domain domain\n\n",
       "RGB-color"},
      {"bz.nrrd", "NRRD0004\ntype: short\ndimension: 3\nsizes: 2 2 2\nencoding: bzip2\n\n",
       "bzip2"},
      {"magic.nrrd", "P5\n2 2\n255\n", "not a NRRD"}};
  for (const Case& c : cases) {
    writeBytes(dir.file(c.file), c.header + std::string(256, '\0'));
    const std::string message = readError(dir.file(c.file));
    EXPECT_NE(message.find(c.file), std::string::npos) << message;
    EXPECT_NE(message.find(c.reason), std::string::npos) << message;
  }
}

TEST(VolumeFileErrors, UnsupportedNiftiTypes) {
  TempDir dir;
  NiftiHeader rgb;
  rgb.dim = {3, 2, 2, 2, 1, 1, 1, 1};
  rgb.datatype = 128;  // RGB24
  rgb.bitpix = 24;
  writeBytes(dir.file("rgb.nii"), rgb.bytes() + std::string(24, '\0'));
  std::string message = readError(dir.file("rgb.nii"));
  EXPECT_NE(message.find("rgb.nii"), std::string::npos) << message;
  EXPECT_NE(message.find("RGB"), std::string::npos) << message;

  NiftiHeader wide = rgb;
  wide.datatype = 1024;  // INT64
  wide.bitpix = 64;
  writeBytes(dir.file("wide.nii"), wide.bytes() + std::string(64, '\0'));
  message = readError(dir.file("wide.nii"));
  EXPECT_NE(message.find("wide.nii"), std::string::npos) << message;
  EXPECT_NE(message.find("64-bit"), std::string::npos) << message;
}

TEST(VolumeFileErrors, NanInFloatNiftiWithNanRefuse) {
  TempDir dir;
  NiftiHeader h;
  h.dim = {3, 2, 2, 1, 1, 1, 1, 1};
  h.datatype = 16;
  h.bitpix = 32;
  std::vector<float> voxels{1, 2, std::numeric_limits<float>::quiet_NaN(), 4};
  writeBytes(dir.file("nan.nii"), h.bytes() + bytesOf(voxels));
  const std::string message = readError(dir.file("nan.nii"), NanPolicy::Refuse);
  EXPECT_NE(message.find("nan.nii"), std::string::npos) << message;
  EXPECT_NE(message.find("voxel (0, 1, 0)"), std::string::npos) << message;
}

TEST(VolumeFileErrors, FourDimensionalFileIsNotOneVolume) {
  TempDir dir;
  const Volume a = patterned(testGeometry(Orientation::Identity), 1);
  const Volume b = patterned(testGeometry(Orientation::Identity), 2);
  VolumeFile::write({&a, &b}, {}, dir.file("two.nrrd"));
  const std::string message = errorOf([&] { VolumeFile::readVolume(dir.file("two.nrrd")); });
  EXPECT_NE(message.find("two.nrrd"), std::string::npos) << message;
  EXPECT_NE(message.find("2 phases"), std::string::npos) << message;
  const std::string refused = errorOf([&] {
    VolumeFile::write({&a, &b}, {}, dir.file("two.mha"));
  });
  EXPECT_NE(refused.find("two.mha"), std::string::npos) << refused;
}

}  // namespace
}  // namespace cardio
