// DicomStackGeometry on slice headers built here: sorting by position along the normal, the
// LPS grid it reports, and each refusal with the files and numbers it names.
#include <gtest/gtest.h>

#include <cmath>

#include "io/dicom/DicomStackGeometry.h"

namespace cardio {
namespace {

// `n` axial 4x3 slices, `step` mm apart along z, listed in the order given by `order`.
std::vector<DicomSlice> axial(int n, double step, bool reversed = false) {
  std::vector<DicomSlice> out;
  for (int k = 0; k < n; ++k) {
    const int z = reversed ? n - 1 - k : k;
    DicomSlice s;
    s.file = "slice" + std::to_string(z) + ".dcm";
    s.rows = 3;
    s.columns = 4;
    s.rowSpacing = 0.6;
    s.columnSpacing = 0.5;
    s.hasPlane = true;
    s.position = {-10.0, 20.0, 30.0 + step * z};
    out.push_back(s);
  }
  return out;
}

std::vector<const DicomSlice*> pointers(const std::vector<DicomSlice>& v) {
  std::vector<const DicomSlice*> p;
  for (const DicomSlice& s : v) p.push_back(&s);
  return p;
}

std::string errorOf(const std::vector<DicomSlice>& v) {
  try {
    DicomStackGeometry::build(pointers(v), "phase 40 %");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(DicomStackGeometry, SortsAlongTheNormalWhateverTheFileOrder) {
  const auto slices = axial(5, 1.25, true);  // files listed from the top down
  const DicomStack s = DicomStackGeometry::build(pointers(slices), "phase 0 %");
  ASSERT_EQ(s.slices.size(), 5u);
  for (int k = 0; k < 5; ++k) EXPECT_EQ(s.slices[k]->file, "slice" + std::to_string(k) + ".dcm");
  const VolumeGeometry& g = s.geometry;
  EXPECT_EQ(g.dimensions, (std::array<int, 3>{4, 3, 5}));
  EXPECT_DOUBLE_EQ(g.spacing[0], 0.5);  // between columns
  EXPECT_DOUBLE_EQ(g.spacing[1], 0.6);  // between rows
  EXPECT_DOUBLE_EQ(g.spacing[2], 1.25);
  EXPECT_EQ(g.origin, (Vec3{-10.0, 20.0, 30.0}));
}

// Slices whose normal points to the feet: k follows the normal, so the origin is the slice
// lowest along it (the highest z).
TEST(DicomStackGeometry, NormalTowardsTheFeet) {
  auto slices = axial(3, 2.0);
  for (DicomSlice& s : slices) s.columnDirection = {0, -1, 0};  // normal = x × -y = -z
  const DicomStack s = DicomStackGeometry::build(pointers(slices), "phase 0 %");
  EXPECT_EQ(s.slices.front()->file, "slice2.dcm");
  EXPECT_DOUBLE_EQ(s.geometry.origin[2], 34.0);
  EXPECT_DOUBLE_EQ(s.geometry.direction[2][2], -1.0);
  EXPECT_DOUBLE_EQ(s.geometry.spacing[2], 2.0);
}

TEST(DicomStackGeometry, DuplicatePositionNamesBothFiles) {
  auto slices = axial(4, 1.0);
  slices[2].position = slices[1].position;
  const std::string m = errorOf(slices);
  EXPECT_NE(m.find("slice1.dcm"), std::string::npos) << m;
  EXPECT_NE(m.find("slice2.dcm"), std::string::npos) << m;
  EXPECT_NE(m.find("duplicate"), std::string::npos) << m;
}

TEST(DicomStackGeometry, GapIsReportedWithPositions) {
  auto slices = axial(6, 1.0);
  slices.erase(slices.begin() + 3);
  const std::string m = errorOf(slices);
  EXPECT_NE(m.find("phase 40 %"), std::string::npos) << m;
  EXPECT_NE(m.find("slice2.dcm at 32 mm"), std::string::npos) << m;
  EXPECT_NE(m.find("slice4.dcm at 34 mm"), std::string::npos) << m;
  EXPECT_NE(m.find("2 mm between"), std::string::npos) << m;
}

TEST(DicomStackGeometry, GantryTiltIsRefusedWithTheAngle) {
  auto slices = axial(5, 1.0);
  const double tilt = 15.0 * 3.14159265358979323846 / 180.0;
  for (int k = 0; k < 5; ++k) slices[k].position[1] += std::tan(tilt) * k;
  const std::string m = errorOf(slices);
  EXPECT_NE(m.find("gantry tilt of 15 degrees"), std::string::npos) << m;
}

TEST(DicomStackGeometry, InconsistentOrientationWithinAPhase) {
  auto slices = axial(3, 1.0);
  const double c = std::cos(0.01), s = std::sin(0.01);
  slices[1].rowDirection = {c, s, 0};
  slices[1].columnDirection = {-s, c, 0};
  const std::string m = errorOf(slices);
  EXPECT_NE(m.find("ImageOrientationPatient"), std::string::npos) << m;
  EXPECT_NE(m.find("slice0.dcm"), std::string::npos) << m;
  EXPECT_NE(m.find("slice1.dcm"), std::string::npos) << m;
}

TEST(DicomStackGeometry, DifferentMatrixWithinAPhase) {
  auto slices = axial(3, 1.0);
  slices[2].rows = 4;
  EXPECT_NE(errorOf(slices).find("Rows/Columns"), std::string::npos);
}

TEST(DicomStackGeometry, PlaneMissingInAStack) {
  auto slices = axial(3, 1.0);
  slices[1].hasPlane = false;
  EXPECT_NE(errorOf(slices).find("slice1.dcm: no ImagePositionPatient"), std::string::npos);
}

}  // namespace
}  // namespace cardio
