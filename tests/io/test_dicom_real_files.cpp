// DICOM files other people wrote: python3-pydicom's test files (scripts/fetch-sample-data.sh
// puts them in CARDIO4D_SAMPLE_DIR/pydicom). Each file tried is listed with what it gives: a
// volume (checked against values computed independently with pydicom 2.3 from the raw pixel
// bytes: sum and two voxels of the rescaled image, position, spacing) or a refusal (exit 2 on
// the command line) whose message says why. Skipped with a message when the files are missing.
#include <gtest/gtest.h>

#include <filesystem>
#include <numeric>

#include "io/dicom/DicomSeriesReader.h"

namespace cardio {
namespace {

namespace fs = std::filesystem;

const std::string kDir = std::string(CARDIO4D_SAMPLE_DIR) + "/pydicom/";

std::string errorOf(const std::string& path) {
  try {
    DicomSeriesReader::read(path);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

#define REQUIRE_SAMPLE(file)                                                        \
  if (!fs::exists(kDir + (file)))                                                   \
    GTEST_SKIP() << kDir << (file) << " missing: run scripts/fetch-sample-data.sh " \
                 << "(python3-pydicom's test files)";

long long voxelSum(const Volume& v) {
  return std::accumulate(v.data(), v.data() + v.voxelCount(), 0LL);
}

// CT_small.dcm: a 128x128 CT slice, explicit VR little endian, intercept -1024.
TEST(DicomRealFiles, CtSmallMatchesPydicom) {
  REQUIRE_SAMPLE("CT_small.dcm");
  const DicomImport r = DicomSeriesReader::read(kDir + "CT_small.dcm");
  const Volume& v = r.series.phase(0).volume;
  EXPECT_EQ(v.dimensions(), (std::array<int, 3>{128, 128, 1}));
  EXPECT_NEAR(v.spacing()[0], 0.661468, 1e-9);
  EXPECT_NEAR(r.series.geometry().origin[0], -158.135803, 1e-9);
  EXPECT_NEAR(r.series.geometry().origin[1], -179.035797, 1e-9);
  EXPECT_NEAR(r.series.geometry().origin[2], -75.699997, 1e-9);
  EXPECT_EQ(v.range(), (std::pair<int16_t, int16_t>{-896, 1167}));
  EXPECT_EQ(voxelSum(v), -1950906);
  EXPECT_EQ(v.at(0, 0, 0), -849);
  EXPECT_EQ(v.at(7, 64, 0), 214);  // pixel 64 * 128 + 7 in file order: rows top-down
  EXPECT_EQ(r.key, "none");
}

// MR_small.dcm in every transfer syntax pydicom ships it in: each decodes to the same image.
class MrSmallVariant : public ::testing::TestWithParam<const char*> {};

TEST_P(MrSmallVariant, DecodesToPydicomsImage) {
  REQUIRE_SAMPLE(GetParam());
  const DicomImport r = DicomSeriesReader::read(kDir + GetParam());
  const Volume& v = r.series.phase(0).volume;
  EXPECT_EQ(v.dimensions(), (std::array<int, 3>{64, 64, 1}));
  EXPECT_EQ(v.range(), (std::pair<int16_t, int16_t>{127, 2145}));
  EXPECT_EQ(voxelSum(v), 2125338);
  EXPECT_EQ(v.at(0, 0, 0), 905);
  EXPECT_EQ(v.at(7, 32, 0), 293);
  EXPECT_NEAR(r.series.geometry().origin[2], 6.6406, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(
    TransferSyntaxes, MrSmallVariant,
    ::testing::Values("MR_small.dcm",                    // explicit VR little endian
                      "MR_small_implicit.dcm",           // implicit VR little endian
                      "MR_small_bigendian.dcm",          // explicit VR big endian
                      "MR_small_expb.dcm",               // explicit VR big endian
                      "MR_small_padded.dcm",             // odd-length padding
                      "MR_small_RLE.dcm",                // RLE lossless (GDCM)
                      "MR_small_jp2klossless.dcm",       // JPEG 2000 lossless (GDCM)
                      "MR_small_jpeg_ls_lossless.dcm"),  // JPEG-LS lossless (GDCM)
    [](const auto& info) {
      std::string n = info.param;
      for (char& c : n)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
      return n;
    });

// Files that load as one image (geometry from the file; where the file has no plane, at the
// origin with a warning).
struct Loads {
  const char* file;
  std::array<int, 3> dimensions;
  bool warns;
};

class DicomRealFileLoads : public ::testing::TestWithParam<Loads> {};

TEST_P(DicomRealFileLoads, AsOneImage) {
  REQUIRE_SAMPLE(GetParam().file);
  const DicomImport r = DicomSeriesReader::read(kDir + GetParam().file);
  EXPECT_EQ(r.series.geometry().dimensions, GetParam().dimensions);
  EXPECT_EQ(!r.warnings.empty(), GetParam().warns);
}

INSTANTIATE_TEST_SUITE_P(
    Pydicom, DicomRealFileLoads,
    ::testing::Values(Loads{"693_J2KI.dcm", {512, 512, 1}, false},               // JPEG 2000 CT
                      Loads{"J2K_pixelrep_mismatch.dcm", {512, 512, 1}, false},  // oblique
                      Loads{"JPEG2000.dcm", {256, 1024, 1}, true},               // no plane
                      Loads{"JPGExtended.dcm", {256, 1024, 1}, true},            // 12-bit JPEG
                      Loads{"JPEG-lossy.dcm", {256, 1024, 1}, true},
                      Loads{"liver_1frame.dcm", {512, 512, 1}, false},
                      Loads{"liver_expb_1frame.dcm", {512, 512, 1}, false},
                      // 32-bit RT dose values above int16: clamped, with a warning.
                      Loads{"rtdose_1frame.dcm", {10, 10, 1}, true},
                      Loads{"rtdose_rle_1frame.dcm", {10, 10, 1}, true},
                      Loads{"badVR.dcm", {10, 10, 1}, true}),
    [](const auto& info) {
      std::string n = info.param.file;
      for (char& c : n)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
      return n;
    });

// Files refused, with the words the message must hold.
struct Refused {
  const char* file;
  const char* says;
};

class DicomRealFileRefused : public ::testing::TestWithParam<Refused> {};

TEST_P(DicomRealFileRefused, WithAReason) {
  REQUIRE_SAMPLE(GetParam().file);
  const std::string m = errorOf(kDir + GetParam().file);
  EXPECT_NE(m.find(GetParam().file), std::string::npos) << m;
  EXPECT_NE(m.find(GetParam().says), std::string::npos) << m;
}

INSTANTIATE_TEST_SUITE_P(
    Pydicom, DicomRealFileRefused,
    ::testing::Values(
        Refused{"MR_truncated.dcm", "pixel data truncated"},
        Refused{"JPEG2000-embedded-sequence-delimiter.dcm",
                "cannot be decoded (transfer syntax JPEG 2000"},
        Refused{"SC_rgb_jpeg.dcm", "cannot be decoded (transfer syntax JPEG Baseline"},
        Refused{"ExplVR_BigEnd.dcm", "not a grayscale image"},
        Refused{"SC_rgb_rle.dcm", "not a grayscale image"},
        Refused{"SC_rgb_jpeg_gdcm.dcm", "not a grayscale image"},
        Refused{"SC_ybr_full_422_uncompressed.dcm", "not a grayscale image"},
        Refused{"SC_rgb_rle_2frame.dcm", "no ImagePositionPatient"},
        Refused{"rtdose.dcm", "duplicate slice"},  // frames placed by GridFrameOffsetVector
        Refused{"image_dfl.dcm", "header cannot be parsed"},  // deflated explicit VR
        Refused{"rtplan_truncated.dcm", "header cannot be parsed"},
        Refused{"empty_charset_LEI.dcm", "no SOP class"},
        Refused{"no_meta.dcm", "1 not DICOM"},  // no preamble: vtkDICOMDirectory passes
        Refused{"ExplVR_LitEndNoMeta.dcm", "1 not DICOM"},
        Refused{"test-SR.dcm", "1 DICOM without an image"},
        Refused{"rtplan.dcm", "1 DICOM without an image"},
        Refused{"rtstruct.dcm", "1 DICOM without an image"},
        Refused{"waveform_ecg.dcm", "1 DICOM without an image"},
        Refused{"reportsi.dcm", "1 DICOM without an image"}),
    [](const auto& info) {
      std::string n = info.param.file;
      for (char& c : n)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
      return n;
    });

// The whole folder at once: damaged files among them (image_dfl.dcm, rtplan_truncated.dcm,
// ...) are refused by name before any stack is chosen.
TEST(DicomRealFiles, WholeFolderRefusesItsDamagedFilesByName) {
  REQUIRE_SAMPLE("CT_small.dcm");
  const std::string m = errorOf(kDir);
  EXPECT_NE(m.find("header cannot be"), std::string::npos) << m;
  EXPECT_NE(m.find(".dcm"), std::string::npos) << m;
}

}  // namespace
}  // namespace cardio
