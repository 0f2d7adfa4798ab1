// Slice positions as scanners write them: ImagePositionPatient rounded to 1 or 2 decimals, or
// full precision (a DS holds at most 16 characters). At 0.625 mm spacing, one decimal makes the
// steps 0.6 and 0.7 mm; the stack is even within what the rounding allows, and its spacing comes
// from its ends. A missing slice is still a gap, and the rounding read from the strings is
// checked against hand-counted decimals.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "io/dicom/DicomFolderScan.h"
#include "io/dicom/DicomSeriesReader.h"
#include "support/DicomElements.h"
#include "support/TempDir.h"

namespace cardio {
namespace {

namespace fs = std::filesystem;

constexpr int kSlices = 24;
constexpr double kStep = 0.625, kZ0 = -187.3;

std::string written(double v, int decimals) {
  char text[32];
  if (decimals < 0)
    std::snprintf(text, sizeof text, "%.10f", v);  // 16 characters at most for these values
  else
    std::snprintf(text, sizeof text, "%.*f", decimals, v);
  return text;
}

// kSlices axial slices kStep apart from kZ0, z written with `decimals` (-1: 10), slice k holding
// stored value 1024 + k everywhere (HU k); `skip` leaves one slice out.
void writeStack(const fs::path& folder, int decimals, int skip = -1) {
  fs::create_directories(folder);
  for (int k = 0; k < kSlices; ++k) {
    if (k == skip) continue;
    CtSlice s;
    s.sop += "." + std::to_string(k + 1);
    s.instanceNumber = k + 1;
    s.position = "-125.5\\-130.5\\" + written(kZ0 + kStep * k, decimals);
    s.stored.assign(20, static_cast<uint16_t>(1024 + k));
    std::ofstream(folder / ("IM" + std::to_string(k)), std::ios::binary) << s.bytes();
  }
}

class DicomPositionPrecision : public ::testing::TestWithParam<int> {};

TEST_P(DicomPositionPrecision, EvenStackLoadsWithItsTrueSpacing) {
  TempDir dir("dicom_precision");
  writeStack(dir.path() / "s", GetParam());
  const DicomImport r = DicomSeriesReader::read((dir.path() / "s").string());
  const VolumeGeometry& g = r.series.geometry();
  ASSERT_EQ(g.dimensions[2], kSlices);
  // Ends rounded by up to half a unit of the last decimal each: the spacing is off by at most
  // one unit over kSlices - 1 steps.
  const double unit = GetParam() < 0 ? 1e-10 : std::pow(10.0, -GetParam());
  EXPECT_NEAR(g.spacing[2], kStep, unit / (kSlices - 1) + 1e-12);
  EXPECT_NEAR(g.origin[2], kZ0, unit / 2 + 1e-12);
  for (int k = 0; k < kSlices; ++k) EXPECT_EQ(r.series.phase(0).volume.at(2, 1, k), k);
}

TEST_P(DicomPositionPrecision, MissingSliceIsStillAGap) {
  TempDir dir("dicom_precision_gap");
  writeStack(dir.path() / "s", GetParam(), 11);
  try {
    DicomSeriesReader::read((dir.path() / "s").string());
    FAIL() << "a missing slice was not refused";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("missing slice or a gap"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("IM10"), std::string::npos) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(Decimals, DicomPositionPrecision, ::testing::Values(1, 2, -1),
                         [](const auto& info) {
                           return info.param < 0 ? std::string("Full")
                                                 : std::to_string(info.param) + "Decimals";
                         });

TEST(DicomPositionPrecision, RoundingIsHalfTheLastWrittenDecimal) {
  TempDir dir("dicom_rounding");
  CtSlice s;
  s.position = "12.3\\-4\\1.25E2";
  std::ofstream(dir.file("one.dcm"), std::ios::binary) << s.bytes();
  const DicomScan scan = DicomFolderScan::scan(dir.file("one.dcm"));
  ASSERT_EQ(scan.slices.size(), 1u);
  EXPECT_DOUBLE_EQ(scan.slices[0].positionRounding[0], 0.05);
  EXPECT_DOUBLE_EQ(scan.slices[0].positionRounding[1], 0.5);
  EXPECT_DOUBLE_EQ(scan.slices[0].positionRounding[2], 0.5);
  EXPECT_DOUBLE_EQ(scan.slices[0].position[2], 125.0);
}

}  // namespace
}  // namespace cardio
