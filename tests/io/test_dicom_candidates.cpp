// Duplicate series beside a 4D study, built byte by byte (support/DicomElements.h): a
// "BestDiast" reconstruction beside per-phase series (Siemens style), a copy of a study under a
// new SeriesInstanceUID. They split by series into candidate studies; the phase-tagged one is
// loaded with its own voxels, the reason given, the others listed; --series picks any of them.
// And the one decision of "same stack": planes whose spacing or orientation differ in the last
// decimals are one stack; planes a pixel's width apart are not.
#include <gtest/gtest.h>

#include <filesystem>

#include "io/dicom/DicomSameStack.h"
#include "io/dicom/DicomSeriesReader.h"
#include "support/DicomElements.h"
#include "support/TempDir.h"

namespace cardio {
namespace {

namespace fs = std::filesystem;

constexpr int kSlices = 6;

void writeSeries(const fs::path& folder, const std::string& name, const CtSlice& s, int base) {
  writeAxialSeries(folder, name, s, kSlices, base);
}

CtSlice siemensPhase(int percent, int seriesNumber) {
  CtSlice s;
  s.series = "1.2.826.0.1.3680043.10.7.1." + std::to_string(seriesNumber);
  s.seriesNumber = seriesNumber;
  s.description = "Cor 0.75 B26f 3 " + std::to_string(percent) + "%";
  s.scanOptions = "TP" + std::to_string(percent) + "PC0965\\PULSTART_P0020PC\\PULSEND_P0080PC";
  s.signedPixels = false;
  return s;
}

// Four Siemens phase series (0, 25, 50, 75 %), values 1000 + 200 p.
void writeSiemensPhases(const fs::path& folder) {
  for (int p = 0; p < 4; ++p)
    writeSeries(folder, "phase" + std::to_string(p), siemensPhase(25 * p, 10 + p), 1000 + 200 * p);
}

bool holdsValues(const Volume& v, int base) {
  for (int k = 0; k < kSlices; ++k)
    for (int n = 0; n < 20; ++n)
      if (v.data()[k * 20 + n] != axialStoredValue(base, k, n) - 1024) return false;
  return true;
}

const char* kBestDiast = "1.2.826.0.1.3680043.10.7.1.99";

TEST(DicomCandidates, BestDiastBesideSiemensPhasesIsListedNotLoaded) {
  TempDir dir("dicom_bestdiast");
  writeSiemensPhases(dir.path());
  CtSlice best;
  best.series = kBestDiast;
  best.seriesNumber = 5;  // before the phases: order does not decide
  best.description = "Cor 0.75 B26f 3 BestDiast 73 %";
  best.signedPixels = false;
  writeSeries(dir.path(), "best", best, 3000);

  const DicomImport r = DicomSeriesReader::read(dir.path().string());
  ASSERT_EQ(r.series.size(), 4u);
  EXPECT_EQ(r.key.rfind("ScanOptions", 0), 0u) << r.key;
  for (int p = 0; p < 4; ++p)
    EXPECT_TRUE(holdsValues(r.series.phase(p).volume, 1000 + 200 * p)) << "phase " << p;
  ASSERT_EQ(r.candidates.size(), 2u);
  EXPECT_EQ(r.candidates[0].phases, 4u);
  EXPECT_EQ(r.candidates[0].seriesUids.size(), 4u);
  EXPECT_EQ(r.candidates[1].seriesUids, std::vector<std::string>{kBestDiast});
  EXPECT_EQ(r.candidates[1].phases, 1u);
  EXPECT_NE(r.candidateReason.find("the only one of 2 candidates with phase tags"),
            std::string::npos)
      << r.candidateReason;
  EXPECT_EQ(r.stacksFound, 1u);

  DicomImportOptions only;
  only.seriesUids = {kBestDiast};
  const DicomImport b = DicomSeriesReader::read(dir.path().string(), only);
  ASSERT_EQ(b.series.size(), 1u);
  EXPECT_TRUE(holdsValues(b.series.phase(0).volume, 3000));
  EXPECT_EQ(b.candidates.size(), 1u);
}

// A BestDiast that carries its phase's tag (TP75PC) conflicts with the 75 % series only; the
// series described like the other phases is the phase, the other one the extra candidate.
TEST(DicomCandidates, BestDiastWithThePhasesTagLosesToTheSeriesLikeItsSiblings) {
  TempDir dir("dicom_bestdiast_tagged");
  writeSiemensPhases(dir.path());
  CtSlice best = siemensPhase(75, 5);
  best.series = kBestDiast;
  best.description = "Cor 0.75 B26f 3 BestDiast 75 %";
  writeSeries(dir.path(), "best", best, 3000);
  const DicomImport r = DicomSeriesReader::read(dir.path().string());
  ASSERT_EQ(r.series.size(), 4u);
  EXPECT_TRUE(holdsValues(r.series.phase(3).volume, 1600));
  ASSERT_EQ(r.candidates.size(), 2u);
  EXPECT_EQ(r.candidates[1].seriesUids, std::vector<std::string>{kBestDiast});
}

// A whole 4D series (three phases by 0020,9241) and its copy under a new SeriesInstanceUID.
TEST(DicomCandidates, CopyUnderANewSeriesUidIsASecondCandidate) {
  TempDir dir("dicom_copy");
  for (int copy = 0; copy < 2; ++copy)
    for (int p = 0; p < 3; ++p) {
      CtSlice s;
      s.series = "1.2.826.0.1.3680043.10.7.2." + std::to_string(copy + 1);
      s.seriesNumber = 2 - copy;  // the copy has the lower number
      s.description = copy ? "Cardiac 3 phases (copy)" : "Cardiac 3 phases";
      s.nominalPercent = 30.0f * p;
      writeSeries(dir.path(), "c" + std::to_string(copy) + "p" + std::to_string(p), s,
                  1000 + 200 * p + 50 * copy);
    }
  const DicomImport r = DicomSeriesReader::read(dir.path().string());
  ASSERT_EQ(r.series.size(), 3u);
  ASSERT_EQ(r.candidates.size(), 2u);
  EXPECT_EQ(r.candidates[0].phases, 3u);
  EXPECT_EQ(r.candidates[1].phases, 3u);
  EXPECT_EQ(r.candidates[0].seriesUids, std::vector<std::string>{"1.2.826.0.1.3680043.10.7.2.2"});
  EXPECT_NE(r.candidateReason.find("first by SeriesNumber"), std::string::npos)
      << r.candidateReason;
  for (int p = 0; p < 3; ++p) EXPECT_TRUE(holdsValues(r.series.phase(p).volume, 1050 + 200 * p));

  DicomImportOptions original;
  original.seriesUids = {"1.2.826.0.1.3680043.10.7.2.1"};
  const DicomImport o = DicomSeriesReader::read(dir.path().string(), original);
  ASSERT_EQ(o.series.size(), 3u);
  for (int p = 0; p < 3; ++p) EXPECT_TRUE(holdsValues(o.series.phase(p).volume, 1000 + 200 * p));
}

TEST(DicomCandidates, UnknownSeriesIsRefusedListingThoseFound) {
  TempDir dir("dicom_noseries");
  writeSiemensPhases(dir.path());
  DicomImportOptions o;
  o.seriesUids = {"1.2.826.0.1.3680043.10.7.1.10", "1.2.3.404"};
  try {
    DicomSeriesReader::read(dir.path().string(), o);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("no series 1.2.3.404"), std::string::npos) << m;
    EXPECT_NE(m.find("1.2.826.0.1.3680043.10.7.1.13 \"Cor 0.75 B26f 3 75%\""), std::string::npos)
        << m;
  }
}

// Spacing written 0.70015 in two phase series and 0.70014999 in the other two, direction cosines
// 0.0005 and 0.00049999: 1e-8 apart, one stack (rounding them to keys at 1e-4 and 1e-3 put them
// in two, and half the phases were left out).
TEST(DicomSameStack, LastDecimalsDoNotSplitAStack) {
  TempDir dir("dicom_decimals");
  for (int p = 0; p < 4; ++p) {
    CtSlice s = siemensPhase(25 * p, 10 + p);
    s.pixelSpacing = p < 2 ? "0.70015\\0.70015" : "0.70014999\\0.70014999";
    s.orientation = p < 2 ? "1\\0.0005\\0\\-0.0005\\1\\0" : "1\\0.00049999\\0\\-0.00049999\\1\\0";
    writeSeries(dir.path(), "phase" + std::to_string(p), s, 1000 + 200 * p);
  }
  const DicomImport r = DicomSeriesReader::read(dir.path().string());
  EXPECT_EQ(r.stacksFound, 1u);
  EXPECT_EQ(r.series.size(), 4u);
}

// A 512 x 512 plane, 0.5 mm between rows, `spacing` between columns.
DicomSlice plane(double spacing, const Vec3& row) {
  DicomSlice s;
  s.rows = 512;
  s.columns = 512;
  s.rowSpacing = 0.5;
  s.columnSpacing = spacing;
  s.rowDirection = row;
  s.hasPlane = true;
  return s;
}

// The tolerance is the largest pixel-centre displacement: 511 pixels times the spacing change,
// or times the spacing and the direction change (a turn about the normal moves the far column
// by 511 x 0.5 x the sine).
TEST(DicomSameStack, PlanesDifferByThePixelCentresTheyMove) {
  const DicomSlice a = plane(0.5, {1, 0, 0});
  EXPECT_EQ(DicomSameStack::planeDifference(a, plane(0.5 + 0.009 / 511, {1, 0, 0})), "");
  EXPECT_EQ(DicomSameStack::planeDifference(a, plane(0.5 + 0.011 / 511, {1, 0, 0})),
            "PixelSpacing");
  const double turn = 0.009 / (511 * 0.5), wide = 0.011 / (511 * 0.5);
  EXPECT_EQ(DicomSameStack::planeDifference(a, plane(0.5, normalized({1, turn, 0}))), "");
  EXPECT_EQ(DicomSameStack::planeDifference(a, plane(0.5, normalized({1, wide, 0}))),
            "ImageOrientationPatient");
  DicomSlice other = a;
  other.kernel = "B46f";
  EXPECT_EQ(DicomSameStack::planeDifference(a, other), "ConvolutionKernel");
}

TEST(DicomSameStack, GridsDifferByTheVoxelCentresTheyMove) {
  VolumeGeometry a;
  a.dimensions = {100, 100, 201};
  a.spacing = {0.5, 0.5, 0.625};
  VolumeGeometry b = a;
  b.spacing[2] = 0.625 + 0.009 / 200;
  EXPECT_EQ(DicomSameStack::gridDifference(a, b), "");
  b.spacing[2] = 0.625 + 0.011 / 200;
  EXPECT_EQ(DicomSameStack::gridDifference(a, b).rfind("spacing", 0), 0u);
  b = a;
  b.origin = {0.006, 0.006, 0};  // 0.0085 mm
  EXPECT_EQ(DicomSameStack::gridDifference(a, b), "");
  b.origin = {0.008, 0.008, 0};  // 0.0113 mm
  EXPECT_EQ(DicomSameStack::gridDifference(a, b).rfind("origin", 0), 0u);
}

}  // namespace
}  // namespace cardio
