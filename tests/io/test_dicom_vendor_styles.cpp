// DICOM written by another tool: scripts/make-vendor-dicom.py (pydicom) writes a small 4D study
// the way Siemens (one series per phase, ScanOptions TP<pct>PC, a BestDiast beside them), GE
// Revolution (one series, 0020,9241, PixelPaddingValue US 63536 on signed pixels, random names),
// GE VCT (the private PctRpeakDelay) and Philips (Enhanced CT, one multi-frame file, feet first)
// scanners write it, with the truth computed from an analytic field. Each must import with the
// truth's phases in order, its grid, and every voxel's HU (padding as kPaddingHu).
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/PaddingHu.h"
#include "io/dicom/DicomSeriesReader.h"
#include "support/TempDir.h"

namespace cardio {
namespace {

using nlohmann::json;

class DicomVendorStyles : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir("dicom_vendors");
    // Debian's interpreter, where python3-pydicom installs (scripts/setup.sh).
    const std::string command = "/usr/bin/python3 '" CARDIO4D_SOURCE_DIR
                                "/scripts/make-vendor-dicom.py' '" +
                                dir_->path().string() + "' > '" + dir_->file("log") + "' 2>&1";
    status_ = std::system(command.c_str());
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  void SetUp() override {
    std::ifstream log(dir_->file("log"));
    const std::string text{std::istreambuf_iterator<char>(log), std::istreambuf_iterator<char>()};
    ASSERT_EQ(status_, 0) << "make-vendor-dicom.py failed (python3-pydicom installed?): " << text;
  }
  static std::string folder(const std::string& style) { return dir_->file(style); }

  // The import of `style` against its truth: phases, R-R, grid, every voxel.
  static DicomImport expectTruth(const std::string& style) {
    const DicomImport r = DicomSeriesReader::read(folder(style));
    json truth;
    std::ifstream(folder(style) + "/truth.json") >> truth;
    const auto percents = truth["phase_percent"].get<std::vector<double>>();
    EXPECT_EQ(r.series.size(), percents.size());
    for (std::size_t k = 0; k < std::min(r.series.size(), percents.size()); ++k)
      EXPECT_NEAR(r.series.phase(k).rrPercent, percents[k], 1e-6) << style << " phase " << k;
    EXPECT_NEAR(r.series.rrIntervalMs(), truth["rr_interval_ms"].get<double>(), 0.01) << style;
    const VolumeGeometry& g = r.series.geometry();
    EXPECT_EQ(g.dimensions, (truth["dimensions"].get<std::array<int, 3>>())) << style;
    for (int a = 0; a < 3; ++a) {
      // PixelSpacing printed to 6 digits, positions to 3 decimals or as float32.
      EXPECT_NEAR(g.spacing[a], truth["spacing_mm"][a].get<double>(), 1e-5) << style << " " << a;
      EXPECT_NEAR(g.origin[a], truth["origin_mm"][a].get<double>(), 1e-4) << style << " " << a;
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(g.direction[a][c], truth["direction"][a][c].get<double>(), 1e-9) << style;
    }
    std::ifstream raw(folder(style) + "/truth.raw", std::ios::binary);
    std::size_t wrong = 0, padding = 0;
    for (std::size_t k = 0; k < r.series.size(); ++k) {
      const Volume& v = r.series.phase(k).volume;
      std::vector<int16_t> expected(v.voxelCount());
      raw.read(reinterpret_cast<char*>(expected.data()), expected.size() * sizeof(int16_t));
      for (std::size_t n = 0; n < expected.size(); ++n) {
        wrong += v.data()[n] != expected[n];
        padding += isPadding(expected[n]);
      }
    }
    EXPECT_TRUE(raw.good()) << style << ": truth.raw shorter than the import";
    EXPECT_EQ(wrong, 0u) << style << ": voxels differing from the truth";
    if (style == "ge") EXPECT_GT(padding, 0u) << "the GE study has padding outside its circle";
    return r;
  }

  static TempDir* dir_;
  static int status_;
};

TempDir* DicomVendorStyles::dir_ = nullptr;
int DicomVendorStyles::status_ = -1;

TEST_F(DicomVendorStyles, SiemensSeriesPerPhaseWithBestDiastBeside) {
  const DicomImport r = expectTruth("siemens");
  EXPECT_EQ(r.key.rfind("ScanOptions", 0), 0u) << r.key;
  ASSERT_EQ(r.candidates.size(), 2u);
  EXPECT_EQ(r.candidates[0].seriesUids.size(), 5u);
  EXPECT_EQ(r.candidates[1].seriesDescriptions,
            std::vector<std::string>{"Cor 0.75 B26f 3 BestDiast 60 %"});
}

TEST_F(DicomVendorStyles, GeRevolutionOneSeriesPaddedOutsideTheFieldOfView) {
  const DicomImport r = expectTruth("ge");
  EXPECT_EQ(r.key.rfind("NominalPercentageOfCardiacPhase", 0), 0u) << r.key;
  EXPECT_EQ(r.candidates.size(), 1u);
}

TEST_F(DicomVendorStyles, GeVctPhaseInItsPrivateTag) {
  const DicomImport r = expectTruth("ge-vct");
  EXPECT_EQ(r.key.rfind("GE PctRpeakDelay", 0), 0u) << r.key;
}

TEST_F(DicomVendorStyles, PhilipsEnhancedCtFeetFirstDecodedOnce) {
  const DicomImport r = expectTruth("philips");
  EXPECT_EQ(r.key.rfind("NominalPercentageOfCardiacPhase", 0), 0u) << r.key;
  EXPECT_EQ(r.multiFrameDecodes, 1u);
}

}  // namespace
}  // namespace cardio
