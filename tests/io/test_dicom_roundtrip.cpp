// Phantom -> DICOM (every layout and vendor style of DicomSeriesWriter) -> DicomSeriesReader:
// voxel-exact, the same LPS geometry (an oblique direction matrix included), the same phases in
// order, and the phase key each style is meant to be found by.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <thread>
#include <tuple>

#include "io/dicom/DicomFolderScan.h"
#include "io/dicom/DicomSeriesReader.h"
#include "io/dicom/DicomSeriesWriter.h"
#include "support/DicomTestSeries.h"
#include "support/TempDir.h"

namespace cardio {
namespace {

namespace fs = std::filesystem;
using Options = DicomExportOptions;

void expectSameSeries(const PhaseSeries& expected, const PhaseSeries& actual) {
  ASSERT_EQ(actual.size(), expected.size());
  const VolumeGeometry &e = expected.geometry(), &a = actual.geometry();
  EXPECT_EQ(a.dimensions, e.dimensions);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(a.spacing[i], e.spacing[i], 1e-6) << "spacing " << i;
    EXPECT_NEAR(a.origin[i], e.origin[i], 1e-5) << "origin " << i;
    for (int j = 0; j < 3; ++j)
      EXPECT_NEAR(a.direction[i][j], e.direction[i][j], 1e-9) << "direction " << i << "," << j;
  }
  for (std::size_t k = 0; k < expected.size(); ++k) {
    EXPECT_NEAR(actual.phase(k).rrPercent, expected.phase(k).rrPercent, 1e-9) << "phase " << k;
    const Volume &ev = expected.phase(k).volume, &av = actual.phase(k).volume;
    ASSERT_EQ(av.voxelCount(), ev.voxelCount());
    EXPECT_EQ(std::memcmp(av.data(), ev.data(), ev.voxelCount() * sizeof(int16_t)), 0)
        << "voxels of phase " << k << " differ";
  }
  // NominalInterval is an integer number of milliseconds.
  EXPECT_NEAR(actual.rrIntervalMs(), expected.rrIntervalMs(), 0.5);
}

struct RoundTripCase {
  const char* name;
  Options options;
  const char* key;  // the phase key the reader must report (its start)
  std::size_t seriesCount;
};

Options with(Options o, void (*change)(Options&)) {
  change(o);
  return o;
}

std::vector<RoundTripCase> roundTripCases() {
  const Options generic = Options::forVendor(Options::Vendor::Generic);
  const Options siemens = Options::forVendor(Options::Vendor::Siemens);
  const Options ge = Options::forVendor(Options::Vendor::Ge);
  return {
      {"GenericPerPhase", generic, "NominalPercentageOfCardiacPhase", 4},
      {"GenericSingle", with(generic, [](Options& o) { o.layout = Options::Layout::Single; }),
       "NominalPercentageOfCardiacPhase", 1},
      {"Siemens", siemens, "ScanOptions", 4},
      {"SiemensPerSliceInterceptFeetFirst",
       with(siemens,
            [](Options& o) {
              o.perSliceIntercept = true;
              o.feetFirst = true;
            }),
       "ScanOptions", 4},
      {"Ge", ge, "NominalPercentageOfCardiacPhase", 1},
      {"GeFeetFirstPerSliceIntercept",
       with(ge,
            [](Options& o) {
              o.feetFirst = true;
              o.perSliceIntercept = true;
              o.seed = 7;
            }),
       "NominalPercentageOfCardiacPhase", 1},
      {"TriggerTimeOnlySingle",
       with(generic,
            [](Options& o) {
              o.layout = Options::Layout::Single;
              o.phaseTags = Options::kTriggerTime;
            }),
       "TriggerTime", 1},
      {"TriggerDelaySequenceOnly",
       with(generic, [](Options& o) { o.phaseTags = Options::kTriggerDelay; }),
       "NominalCardiacTriggerDelayTime", 4},
      {"TemporalPositionOnly",
       with(generic, [](Options& o) { o.phaseTags = Options::kTemporalPosition; }),
       "TemporalPositionIdentifier", 4},
  };
}

class DicomRoundTrip : public ::testing::TestWithParam<RoundTripCase> {};

TEST_P(DicomRoundTrip, ObliqueSeriesComesBackVoxelExact) {
  TempDir dir("dicom");
  const PhaseSeries series = obliqueSeries();
  const std::vector<std::string> files =
      DicomSeriesWriter(GetParam().options).write(series, dir.file("out"));
  EXPECT_EQ(files.size(), 4u * 32u);
  const DicomImport r = DicomSeriesReader::read(dir.file("out"));
  EXPECT_EQ(r.key.rfind(GetParam().key, 0), 0u) << r.key;
  std::set<std::string> seriesUids;
  for (const DicomPhaseReport& p : r.phases)
    seriesUids.insert(p.seriesUids.begin(), p.seriesUids.end());
  EXPECT_EQ(seriesUids.size(), GetParam().seriesCount);
  EXPECT_EQ(r.stacksFound, 1u);
  EXPECT_EQ(r.nonDicomFiles, 0u);
  expectSameSeries(series, r.series);
}

INSTANTIATE_TEST_SUITE_P(Styles, DicomRoundTrip, ::testing::ValuesIn(roundTripCases()),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(DicomRoundTrip, PhantomGeometryAndTimingSurvive) {
  TempDir dir("dicom");
  const PhaseSeries series = phantomSeries(5);
  DicomSeriesWriter(Options()).write(series, dir.file("out"));
  const DicomImport r = DicomSeriesReader::read(dir.file("out"));
  expectSameSeries(series, r.series);
  ASSERT_EQ(r.phases.size(), 5u);
  EXPECT_EQ(r.phases[3].slices, 32u);
  EXPECT_TRUE(r.warnings.empty()) << r.warnings.front();
}

// Files moved into nested folders, names without extension, foreign files beside them.
TEST(DicomRoundTrip, AnyDepthAnyNameForeignFilesCounted) {
  TempDir dir("dicom");
  const PhaseSeries series = phantomSeries();
  const std::vector<std::string> files =
      DicomSeriesWriter(Options::forVendor(Options::Vendor::Ge)).write(series, dir.file("flat"));
  for (std::size_t i = 0; i < files.size(); ++i) {
    const fs::path to = dir.path() / "study" / ("a" + std::to_string(i % 3)) /
                        ("b" + std::to_string(i % 5)) / ("x" + std::to_string(i));
    fs::create_directories(to.parent_path());
    fs::rename(files[i], to);
  }
  std::ofstream(dir.file("study/README.txt")) << "not DICOM\n";
  std::ofstream(dir.file("study/a1/notes.dcm")) << "neither is this, despite the name\n";
  const DicomImport r = DicomSeriesReader::read(dir.file("study"));
  EXPECT_EQ(r.nonDicomFiles, 2u);
  EXPECT_EQ(r.files, files.size() + 2);
  expectSameSeries(series, r.series);
}

// The habits the styles promise are in the files themselves, as a reader sees the headers.
TEST(DicomExportStyles, VendorHabitsAreInTheHeaders) {
  TempDir dir("dicom");
  const PhaseSeries series = phantomSeries();
  Options siemens = Options::forVendor(Options::Vendor::Siemens);
  siemens.perSliceIntercept = true;
  DicomSeriesWriter(siemens).write(series, dir.file("siemens"));
  const DicomScan s = DicomFolderScan::scan(dir.file("siemens"));
  std::set<double> intercepts;
  std::set<std::string> seriesUids;
  for (const DicomSlice& slice : s.slices) {
    EXPECT_EQ(slice.pixelRepresentation, 0) << slice.file;
    EXPECT_LE(slice.rescaleIntercept, -1024.0);
    EXPECT_FALSE(slice.nominalPercent || slice.triggerTimeMs || slice.temporalPosition);
    EXPECT_EQ(slice.scanOptions.rfind("TP", 0), 0u);
    intercepts.insert(slice.rescaleIntercept);
    seriesUids.insert(slice.seriesUid);
  }
  EXPECT_EQ(intercepts.size(), 4u);
  EXPECT_EQ(seriesUids.size(), 4u);

  DicomSeriesWriter(Options::forVendor(Options::Vendor::Ge)).write(series, dir.file("ge"));
  const DicomScan g = DicomFolderScan::scan(dir.file("ge"));
  ASSERT_EQ(g.slices.size(), 128u);
  std::size_t extensionless = 0, outOfOrder = 0;
  std::set<int> instances;
  for (const DicomSlice& slice : g.slices) {
    EXPECT_EQ(slice.pixelRepresentation, 1);
    EXPECT_TRUE(slice.nominalPercent.has_value());
    extensionless += fs::path(slice.file).extension().empty();
    instances.insert(slice.instanceNumber);
  }
  // Instance numbers are a permutation of 1..128 that does not follow the stacking order.
  EXPECT_EQ(instances.size(), 128u);
  EXPECT_EQ(*instances.begin(), 1);
  EXPECT_EQ(*instances.rbegin(), 128);
  for (const DicomSlice& a : g.slices)
    for (const DicomSlice& b : g.slices)
      outOfOrder += a.nominalPercent == b.nominalPercent && a.position[2] < b.position[2] &&
                    a.instanceNumber > b.instanceNumber;
  EXPECT_GT(outOfOrder, 100u);
  EXPECT_EQ(extensionless, 128u);
}

// Overwrites the 4-byte value of an explicit-VR little-endian FL element in place.
void patchFloatTag(const std::string& file, uint16_t group, uint16_t element, float value) {
  std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  const char tag[8] = {char(group & 0xff),
                       char(group >> 8),
                       char(element & 0xff),
                       char(element >> 8),
                       'F',
                       'L',
                       4,
                       0};
  const auto at = bytes.find(std::string(tag, 8));
  ASSERT_NE(at, std::string::npos) << file;
  f.seekp(static_cast<std::streamoff>(at + 8));
  f.write(reinterpret_cast<const char*>(&value), sizeof value);
}

// A closed loop exported with its last phase at 100 %: the repeat of 0 % is dropped.
TEST(DicomRoundTrip, HundredPercentRepeatOfZeroIsDropped) {
  TempDir dir("dicom");
  const PhaseSeries series = phantomSeries(5);  // 0, 20, 40, 60, 80 %
  Options o;
  o.phaseTags = Options::kNominalPercentage;
  const std::vector<std::string> files = DicomSeriesWriter(o).write(series, dir.file("out"));
  for (std::size_t i = 4 * 32; i < files.size(); ++i)
    patchFloatTag(files[i], 0x0020, 0x9241, 100.0f);
  const DicomImport r = DicomSeriesReader::read(dir.file("out"));
  ASSERT_EQ(r.series.size(), 4u);
  EXPECT_DOUBLE_EQ(r.series.phase(3).rrPercent, 60.0);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("100 %"), std::string::npos) << r.warnings[0];
  EXPECT_EQ(std::memcmp(r.series.phase(0).volume.data(), series.phase(0).volume.data(),
                        series.phase(0).volume.voxelCount() * sizeof(int16_t)),
            0);
}

}  // namespace
}  // namespace cardio

namespace cardio {
namespace {

// Progress reports headers up to the file count, then each phase's pixels, from the caller's
// thread, never going backwards within a stage.
TEST(DicomImportProgress, HeadersThenPixelsPhaseByPhase) {
  TempDir dir("dicom");
  DicomSeriesWriter(DicomExportOptions()).write(phantomSeries(), dir.file("out"));
  const std::thread::id caller = std::this_thread::get_id();
  std::vector<std::tuple<std::string, std::size_t, std::size_t>> calls;
  DicomImportOptions options;
  options.progress = [&](const char* stage, std::size_t done, std::size_t total) {
    EXPECT_EQ(std::this_thread::get_id(), caller);
    calls.emplace_back(stage, done, total);
  };
  DicomSeriesReader::read(dir.file("out"), options);
  ASSERT_FALSE(calls.empty());
  EXPECT_EQ(calls.back(), std::make_tuple(std::string("pixels"), std::size_t{4}, std::size_t{4}));
  std::size_t headersDone = 0, pixelCalls = 0;
  for (const auto& [stage, done, total] : calls) {
    if (stage == "headers") {
      EXPECT_EQ(pixelCalls, 0u) << "headers after pixels";
      EXPECT_EQ(total, 128u);
      EXPECT_GE(done, headersDone);
      headersDone = done;
    } else {
      EXPECT_EQ(done, pixelCalls++);
    }
  }
  EXPECT_EQ(headersDone, 128u);
  EXPECT_EQ(pixelCalls, 5u);
}

}  // namespace
}  // namespace cardio
