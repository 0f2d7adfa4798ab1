// Damaged or inconsistent DICOM exports made from a good one: each is refused with a message
// naming the file (or phases) and what is wrong, never a crash or a silently reshaped series.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "io/dicom/DicomSeriesReader.h"
#include "io/dicom/DicomSeriesWriter.h"
#include "io/volume/SeriesLoader.h"
#include "support/DicomTestSeries.h"
#include "support/TempDir.h"

namespace cardio {
namespace {

namespace fs = std::filesystem;

struct Export {
  TempDir dir{"dicom_bad"};
  std::vector<std::string> files;  // phase-major, slices in stacking order
  std::string folder = dir.file("study");
  Export() { files = DicomSeriesWriter(DicomExportOptions()).write(phantomSeries(), folder); }
  const std::string& file(int phase, int slice) const { return files[phase * 32 + slice]; }
};

std::string errorOf(const std::string& path) {
  try {
    DicomSeriesReader::read(path);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

std::string bytesOf(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void writeBytes(const std::string& file, const std::string& bytes) {
  std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes;
}

TEST(DicomBadInput, TruncatedPixelData) {
  Export e;
  const std::string victim = e.file(1, 7);
  const std::string bytes = bytesOf(victim);
  writeBytes(victim, bytes.substr(0, bytes.size() - 100));
  const std::string m = errorOf(e.folder);
  EXPECT_NE(m.find(victim), std::string::npos) << m;
  EXPECT_NE(m.find("truncated"), std::string::npos) << m;
}

TEST(DicomBadInput, MissingPixelData) {
  Export e;
  const std::string victim = e.file(2, 0);
  const std::string bytes = bytesOf(victim);
  const auto pixelData = bytes.rfind(std::string("\xe0\x7f\x10\x00", 4));
  ASSERT_NE(pixelData, std::string::npos);
  writeBytes(victim, bytes.substr(0, pixelData));
  const std::string m = errorOf(e.folder);
  EXPECT_NE(m.find(victim + ": no pixel data"), std::string::npos) << m;
}

TEST(DicomBadInput, DuplicatePositionNamesBothFiles) {
  Export e;
  const std::string copy = e.folder + "/series_00/copy_of_slice_5";
  fs::copy_file(e.file(0, 5), copy);
  const std::string m = errorOf(e.folder);
  EXPECT_NE(m.find("duplicate slice"), std::string::npos) << m;
  EXPECT_NE(m.find(copy), std::string::npos) << m;
  EXPECT_NE(m.find(e.file(0, 5)), std::string::npos) << m;
}

TEST(DicomBadInput, UnequalPhaseCountsNameThePhases) {
  Export e;
  fs::remove(e.file(2, 31));  // the top slice: no gap, one slice fewer
  const std::string m = errorOf(e.folder);
  EXPECT_NE(m.find("phase 0 % has 32 slices"), std::string::npos) << m;
  EXPECT_NE(m.find("phase 50 % has 31"), std::string::npos) << m;
}

TEST(DicomBadInput, MissingSliceIsAGapWithPositions) {
  Export e;
  fs::remove(e.file(3, 10));
  const std::string m = errorOf(e.folder);
  EXPECT_NE(m.find("phase 75 %"), std::string::npos) << m;
  EXPECT_NE(m.find(e.file(3, 9)), std::string::npos) << m;
  EXPECT_NE(m.find(e.file(3, 11)), std::string::npos) << m;
  EXPECT_NE(m.find("missing slice"), std::string::npos) << m;
}

TEST(DicomBadInput, FolderWithNoImages) {
  TempDir dir("dicom_bad");
  fs::create_directories(dir.file("docs/deeper"));
  std::ofstream(dir.file("docs/readme.txt")) << "hello\n";
  std::ofstream(dir.file("docs/deeper/IM0001.dcm")) << "not really\n";
  const std::string m = errorOf(dir.file("docs"));
  EXPECT_NE(m.find("no DICOM image found (2 file(s): 2 not DICOM"), std::string::npos) << m;
  // Through loadSeries, a folder without images is also not a 4D folder: both are said.
  try {
    loadSeries(dir.file("docs"));
    ADD_FAILURE() << "loaded";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("manifest.json"), std::string::npos) << e.what();
  }
}

// A file that calls itself DICOM (preamble + "DICM") but whose header is garbage.
TEST(DicomBadInput, CorruptHeaderNamesTheFile) {
  Export e;
  const std::string victim = e.file(0, 3);
  std::string bytes = bytesOf(victim);
  for (std::size_t i = 132 + 12; i < 400 && i < bytes.size(); ++i) bytes[i] = '\xff';
  writeBytes(victim, bytes);
  const std::string m = errorOf(e.folder);
  EXPECT_NE(m.find(victim), std::string::npos) << m;
}

TEST(DicomBadInput, UnreadableFilesAreCounted) {
  if (::geteuid() == 0) GTEST_SKIP() << "running as root: permissions do not stop reading";
  Export e;
  for (const std::string& f : e.files) fs::permissions(f, fs::perms::none);
  const std::string m = errorOf(e.folder);
  EXPECT_NE(m.find("128 unreadable"), std::string::npos) << m;
}

}  // namespace
}  // namespace cardio

namespace cardio {
namespace {

// Asked to, a missing slice is interpolated from its neighbours onto the median spacing: the
// other slices come back exact, the missing one is their rounded mean, with a warning.
TEST(DicomGapResampling, MissingSliceIsInterpolated) {
  Export e;
  fs::remove(e.file(3, 10));
  DicomImportOptions options;
  options.resampleGaps = true;
  const DicomImport r = DicomSeriesReader::read(e.folder, options);
  ASSERT_EQ(r.series.size(), 4u);
  const PhaseSeries truth = phantomSeries();
  EXPECT_TRUE(r.series.geometry().sameAs(truth.geometry(), 1e-6));
  const Volume &got = r.series.phase(3).volume, &want = truth.phase(3).volume;
  std::size_t wrong = 0;
  for (int k = 0; k < 32; ++k)
    for (int j = 0; j < 32; ++j)
      for (int i = 0; i < 32; ++i) {
        const int expected =
            k == 10 ? static_cast<int>(std::lround((want.at(i, j, 9) + want.at(i, j, 11)) / 2.0))
                    : want.at(i, j, k);
        wrong += got.at(i, j, k) != expected;
      }
  EXPECT_EQ(wrong, 0u);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("resampled to 32 slices"), std::string::npos) << r.warnings[0];
  EXPECT_NE(r.warnings[0].find("phase 75 %"), std::string::npos) << r.warnings[0];
}

}  // namespace
}  // namespace cardio

namespace cardio {
namespace {

// A tilted gantry's stack of a linear HU ramp (a function of patient position only): refused
// with the angle by default; rectified on request onto planes along the normal, where interior
// voxels (3 source voxels from any edge: the rectifier's windowed-sinc kernel) hold the ramp at
// their own patient position.
TEST(DicomGantryTilt, RefusedWithTheAngleOrRectified) {
  TempDir dir("dicom_tilt");
  const double tilt = 12.0, tanTilt = std::tan(tilt * 3.14159265358979323846 / 180.0);
  VolumeGeometry g = phantomSeries(1).geometry();  // 32^3, 6.25 mm, axial
  auto ramp = [](const Vec3& p) { return 2.0 * p[0] - 3.0 * p[1] + 1.5 * p[2]; };
  Volume sheared(g);
  for (int k = 0; k < 32; ++k)
    for (int j = 0; j < 32; ++j)
      for (int i = 0; i < 32; ++i) {
        Vec3 p = g.voxelToWorld({double(i), double(j), double(k)});
        p[1] += k * g.spacing[2] * tanTilt;  // the slice's shift along its column direction
        sheared.at(i, j, k) = static_cast<int16_t>(std::lround(ramp(p)));
      }
  PhaseSeries series;
  series.add(std::move(sheared), 0.0);
  DicomExportOptions o;
  o.gantryTiltDegrees = tilt;
  DicomSeriesWriter(o).write(series, dir.file("tilted"));

  const std::string m = errorOf(dir.file("tilted"));
  EXPECT_NE(m.find("gantry tilt of 12 degrees"), std::string::npos) << m;

  DicomImportOptions rectify;
  rectify.rectifyTilt = true;
  const DicomImport r = DicomSeriesReader::read(dir.file("tilted"), rectify);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("gantry tilt of 12 degrees"), std::string::npos) << r.warnings[0];
  const Volume& v = r.series.phase(0).volume;
  const VolumeGeometry& rg = v.geometry();
  EXPECT_NEAR(rg.direction[2][2], 1.0, 1e-9);  // planes now perpendicular to the stack
  EXPECT_NEAR(rg.spacing[2], g.spacing[2], 1e-9);
  std::size_t interior = 0;
  double worst = 0;
  for (int k = 0; k < 32; ++k)
    for (int j = 0; j < 32; ++j)
      for (int i = 0; i < 32; ++i) {
        const Vec3 p = rg.voxelToWorld({double(i), double(j), double(k)});
        const double ks = (p[2] - g.origin[2]) / g.spacing[2];
        const double js = (p[1] - g.origin[1] - ks * g.spacing[2] * tanTilt) / g.spacing[1];
        const double is = (p[0] - g.origin[0]) / g.spacing[0];
        if (std::min({is, js, ks}) < 3 || std::max({is, js, ks}) > 28) continue;
        ++interior;
        worst = std::max(worst, std::abs(v.at(i, j, k) - ramp(p)));
      }
  EXPECT_GT(interior, 32u * 32u * 32u / 3);
  // Rounding to int16 before and after (0.5 HU each) plus the windowed sinc's overshoot on the
  // rounded input; a voxel's worth of misplacement would be >= 9 HU on this ramp.
  EXPECT_LE(worst, 1.5) << "over " << interior << " interior voxels";
}

}  // namespace
}  // namespace cardio

namespace cardio {
namespace {

// One slice of a phase's series turned on its side (ImageOrientationPatient rewritten in place):
// the series is refused naming the odd file and an ordinary one, and what differs.
TEST(DicomBadInput, InconsistentOrientationWithinAPhase) {
  Export e;
  const std::string victim = e.file(1, 12);
  std::string bytes = bytesOf(victim);
  const std::string axial = "1\\0\\0\\0\\1\\0", coronal = "1\\0\\0\\0\\0\\1";
  const auto at = bytes.find(axial);
  ASSERT_NE(at, std::string::npos);
  bytes.replace(at, axial.size(), coronal);
  writeBytes(victim, bytes);
  const std::string m = errorOf(e.folder);
  EXPECT_NE(m.find("ImageOrientationPatient differs"), std::string::npos) << m;
  EXPECT_NE(m.find(victim), std::string::npos) << m;
  EXPECT_NE(m.find("/series_01/"), std::string::npos) << m;
}

}  // namespace
}  // namespace cardio
