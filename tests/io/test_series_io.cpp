// 4D series on disk: folders with manifest.json and single 4D NRRD/NIfTI files round-trip
// bit-exact with their R-R timing; the INPUT loader; bad manifests and phase files refused with
// a message naming the file.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <stdexcept>
#include <string>
#include <unistd.h>

#include "support/TempDir.h"
#include "io/volume/SeriesFile.h"
#include "io/volume/SeriesLoader.h"
#include "io/volume/VolumeFile.h"

namespace cardio {
namespace {

namespace fs = std::filesystem;

VolumeGeometry obliqueGeometry() {
  VolumeGeometry g;
  g.dimensions = {6, 5, 3};
  g.spacing = {0.6, 0.8, 2.5};
  g.origin = {-40.2, 17.9, -3.3};
  const double c = std::cos(0.4), s = std::sin(0.4);
  g.direction = Mat3{{{c, 0, s}, {0, 1, 0}, {-s, 0, c}}};
  return g;
}

Volume noise(const VolumeGeometry& g, unsigned seed) {
  Volume v(g);
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> value(-32768, 32767);
  for (std::size_t i = 0; i < v.voxelCount(); ++i) v.data()[i] = static_cast<int16_t>(value(rng));
  return v;
}

// Three phases at unequal R-R positions, so stored percentages are distinguishable from the
// equally spaced default.
PhaseSeries threePhases(const VolumeGeometry& g = obliqueGeometry()) {
  PhaseSeries s(901.5);
  s.add(noise(g, 1), 0.0);
  s.add(noise(g, 2), 35.0);
  s.add(noise(g, 3), 72.5);
  return s;
}

void expectSameSeries(const PhaseSeries& a, const PhaseSeries& b, double geometryTolerance) {
  ASSERT_EQ(a.size(), b.size());
  EXPECT_DOUBLE_EQ(a.rrIntervalMs(), b.rrIntervalMs());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_DOUBLE_EQ(a.phase(k).rrPercent, b.phase(k).rrPercent) << "phase " << k;
    const Volume &va = a.phase(k).volume, &vb = b.phase(k).volume;
    ASSERT_EQ(va.dimensions(), vb.dimensions());
    for (std::size_t i = 0; i < va.voxelCount(); ++i)
      ASSERT_EQ(va.data()[i], vb.data()[i]) << "phase " << k << " voxel " << i;
  }
  const VolumeGeometry &ga = a.geometry(), &gb = b.geometry();
  for (int r = 0; r < 3; ++r) {
    EXPECT_NEAR(ga.spacing[r], gb.spacing[r], geometryTolerance);
    EXPECT_NEAR(ga.origin[r], gb.origin[r], geometryTolerance);
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(ga.direction[r][c], gb.direction[r][c], geometryTolerance);
  }
}

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no std::invalid_argument thrown)";
}

void writeText(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

// ---------------------------------------------------------------------------------------------

class FolderRoundTrip : public ::testing::TestWithParam<std::string> {};

TEST_P(FolderRoundTrip, PhasesTimingAndGeometry) {
  TempDir dir;
  const PhaseSeries original = threePhases();
  const auto written = saveSeries(original, dir.file("series"), GetParam());
  ASSERT_EQ(written.size(), 4u);
  EXPECT_EQ(fs::path(written.back()).filename(), "manifest.json");
  EXPECT_EQ(fs::path(written.front()).filename(), "phase_00." + GetParam());
  expectSameSeries(original, loadSeries(dir.file("series")), 1e-5);
}

INSTANTIATE_TEST_SUITE_P(PhaseFormats, FolderRoundTrip,
                         ::testing::Values("mha", "mhd", "nrrd", "nii", "nii.gz"),
                         [](const auto& info) {
                           std::string n = info.param;
                           return n == "nii.gz" ? std::string("niigz") : n;
                         });

class FileRoundTrip : public ::testing::TestWithParam<std::string> {};

TEST_P(FileRoundTrip, OneFourDimensionalFile) {
  TempDir dir;
  const PhaseSeries original = threePhases();
  const std::string path = dir.file("series." + GetParam());
  EXPECT_EQ(saveSeries(original, path), std::vector<std::string>{path});
  expectSameSeries(original, loadSeries(path), 1e-5);
}

INSTANTIATE_TEST_SUITE_P(FourDFormats, FileRoundTrip, ::testing::Values("nrrd", "nii", "nii.gz"),
                         [](const auto& info) {
                           std::string n = info.param;
                           return n == "nii.gz" ? std::string("niigz") : n;
                         });

TEST(SeriesFile, ManifestListsPhasesInOrder) {
  TempDir dir;
  SeriesFile::writeFolder(threePhases(), dir.file("s"));
  std::ifstream in(dir.file("s/manifest.json"));
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(text.find("\"format\": \"cardio4d-series\""), std::string::npos) << text;
  EXPECT_NE(text.find("\"rr_interval_ms\": 901.5"), std::string::npos) << text;
  EXPECT_LT(text.find("phase_00.mha"), text.find("phase_02.mha")) << text;
}

// The DICOM study's identifiers travel with an imported folder (core/workspace/StudyIdentity
// reads them there); a folder of no DICOM study has none and writes no "dicom" block.
TEST(SeriesFile, ManifestKeepsTheDicomUids) {
  TempDir dir;
  PhaseSeries s = threePhases();
  SeriesFile::writeFolder(s, dir.file("plain"));
  EXPECT_TRUE(SeriesFile::readFolder(dir.file("plain")).dicomUids().empty());
  std::ifstream plain(dir.file("plain/manifest.json"));
  EXPECT_EQ(std::string((std::istreambuf_iterator<char>(plain)), {}).find("dicom"),
            std::string::npos);
  s.setDicomUids({"1.2.3", {"1.2.3.1", "1.2.3.2"}, "1.2.3.9"});
  SeriesFile::writeFolder(s, dir.file("dicom"));
  const DicomUids back = SeriesFile::readFolder(dir.file("dicom")).dicomUids();
  EXPECT_EQ(back.study, "1.2.3");
  EXPECT_EQ(back.series, (std::vector<std::string>{"1.2.3.1", "1.2.3.2"}));
  EXPECT_EQ(back.frameOfReference, "1.2.3.9");
}

TEST(SeriesFile, FourDimensionalNrrdWithoutTimingIsEquallySpaced) {
  TempDir dir;
  const VolumeGeometry g = obliqueGeometry();
  const Volume a = noise(g, 1), b = noise(g, 2), c = noise(g, 3), d = noise(g, 4);
  VolumeFile::write({&a, &b, &c, &d}, {}, dir.file("plain.nrrd"));
  const PhaseSeries s = loadSeries(dir.file("plain.nrrd"));
  ASSERT_EQ(s.size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) EXPECT_DOUBLE_EQ(s.phase(k).rrPercent, 25.0 * k);
  EXPECT_DOUBLE_EQ(s.rrIntervalMs(), PhaseSeries().rrIntervalMs());
  EXPECT_EQ(s.phase(3).volume.data()[17], d.data()[17]);
}

TEST(SeriesFile, ThreeDimensionalFileIsOnePhaseAtZero) {
  TempDir dir;
  const Volume v = noise(obliqueGeometry(), 9);
  VolumeFile::write(v, dir.file("one.mha"));
  const PhaseSeries s = loadSeries(dir.file("one.mha"));
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s.phase(0).rrPercent, 0.0);
  EXPECT_EQ(s.phase(0).volume.data()[5], v.data()[5]);
}

TEST(SeriesLoader, PhantomSpecGivesTheRequestedSeries) {
  const PhaseSeries s = loadSeries("phantom:size=48,phases=4,hr=60");
  ASSERT_EQ(s.size(), 4u);
  EXPECT_EQ(s.geometry().dimensions, (std::array<int, 3>{48, 48, 48}));
  EXPECT_DOUBLE_EQ(s.rrIntervalMs(), 1000.0);
  EXPECT_DOUBLE_EQ(s.phase(1).rrPercent, 25.0);
}

// ---------------------------------------------------------------------------------------------

TEST(SeriesFileErrors, MissingInput) {
  TempDir dir;
  const std::string message = errorOf([&] { loadSeries(dir.file("nowhere")); });
  EXPECT_NE(message.find("nowhere"), std::string::npos) << message;
  EXPECT_NE(message.find("no such file"), std::string::npos) << message;
}

TEST(SeriesFileErrors, FolderWithoutManifest) {
  TempDir dir;
  fs::create_directories(dir.file("bare"));
  const std::string message = errorOf([&] { loadSeries(dir.file("bare")); });
  EXPECT_NE(message.find("bare"), std::string::npos) << message;
  EXPECT_NE(message.find("manifest.json"), std::string::npos) << message;
}

struct ManifestCase {
  const char* name;
  std::string manifest;
  const char* mentions;  // besides the manifest's path
};

class BadManifest : public ::testing::TestWithParam<ManifestCase> {};

TEST_P(BadManifest, IsRefusedNamingTheManifest) {
  TempDir dir;
  SeriesFile::writeFolder(threePhases(), dir.file("s"));
  writeText(dir.file("s/manifest.json"), GetParam().manifest);
  const std::string message = errorOf([&] { loadSeries(dir.file("s")); });
  EXPECT_NE(message.find("manifest.json"), std::string::npos) << message;
  EXPECT_NE(message.find(GetParam().mentions), std::string::npos) << message;
}

const std::string kHead = R"({"format":"cardio4d-series","version":1,"rr_interval_ms":800,)";

INSTANTIATE_TEST_SUITE_P(
    Manifests, BadManifest,
    ::testing::Values(
        ManifestCase{"NotJson", "{\"format\": \"cardio4d-series\", phases: [", "not valid JSON"},
        ManifestCase{"WrongFormat", R"({"format":"other","version":1,"phases":[]})",
                     "cardio4d-series"},
        ManifestCase{"MissingFile",
                     kHead + R"("phases":[{"file":"phase_00.mha","rr_percent":0},)" +
                         R"({"file":"phase_07.mha","rr_percent":50}]})",
                     "phase_07.mha"},
        ManifestCase{"NonIncreasing",
                     kHead + R"("phases":[{"file":"phase_00.mha","rr_percent":40},)" +
                         R"({"file":"phase_01.mha","rr_percent":40}]})",
                     "must increase"},
        ManifestCase{"OutOfRange",
                     kHead + R"("phases":[{"file":"phase_00.mha","rr_percent":100}]})",
                     "outside [0, 100)"},
        ManifestCase{"NoPhases", kHead + R"("phases":[]})", "non-empty"},
        ManifestCase{"DicomUidNotText",
                     kHead + R"("dicom":{"study_uid":7},"phases":[{"file":"phase_00.mha",)" +
                         R"("rr_percent":0}]})",
                     "\"study_uid\" must be a string"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(SeriesFileErrors, PhaseOfAnotherGeometryNamesItsFile) {
  TempDir dir;
  SeriesFile::writeFolder(threePhases(), dir.file("s"));
  VolumeGeometry other = obliqueGeometry();
  other.dimensions = {6, 5, 4};
  VolumeFile::write(noise(other, 5), dir.file("s/phase_01.mha"));
  const std::string message = errorOf([&] { loadSeries(dir.file("s")); });
  EXPECT_NE(message.find("phase_01.mha"), std::string::npos) << message;
  EXPECT_NE(message.find("differs from phase 0"), std::string::npos) << message;
}

TEST(SeriesFileErrors, CorruptPhaseFileNamesItsFile) {
  TempDir dir;
  SeriesFile::writeFolder(threePhases(), dir.file("s"));
  fs::resize_file(dir.file("s/phase_02.mha"), fs::file_size(dir.file("s/phase_02.mha")) - 10);
  const std::string message = errorOf([&] { loadSeries(dir.file("s")); });
  EXPECT_NE(message.find("phase_02.mha"), std::string::npos) << message;
  EXPECT_NE(message.find("truncated"), std::string::npos) << message;
}

TEST(SeriesFileErrors, FourDimensionalMetaImageIsRefused) {
  TempDir dir;
  const std::string message = errorOf([&] { saveSeries(threePhases(), dir.file("s.mha")); });
  EXPECT_NE(message.find("s.mha"), std::string::npos) << message;
}

TEST(SeriesFileErrors, NiftiCannotHoldManyUnequalPositions) {
  TempDir dir;
  const VolumeGeometry g = obliqueGeometry();
  PhaseSeries s;
  for (int k = 0; k < 20; ++k) s.add(noise(g, k), 1.0 + 4.7 * k);
  const std::string message = errorOf([&] { saveSeries(s, dir.file("many.nii")); });
  EXPECT_NE(message.find("many.nii"), std::string::npos) << message;
  saveSeries(s, dir.file("many.nrrd"));  // NRRD holds any number
  EXPECT_DOUBLE_EQ(loadSeries(dir.file("many.nrrd")).phase(19).rrPercent, 1.0 + 4.7 * 19);
}

}  // namespace
}  // namespace cardio
