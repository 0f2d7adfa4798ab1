// PixelPaddingValue (and PixelPaddingRangeLimit), in stored values before rescale, signed or
// unsigned per PixelRepresentation, on slices built byte by byte: padding becomes kPaddingHu
// (-32768) and nothing else does; the HU histogram leaves it out. Without it, GE's -2000 reads
// -3024 HU and unsigned 0 with intercept -1024 reads as air, both counted as tissue.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>

#include "core/PaddingHu.h"
#include "core/analysis/HuHistogram.h"
#include "io/dicom/DicomFolderScan.h"
#include "io/dicom/DicomSeriesReader.h"
#include "io/dicom/DicomSeriesWriter.h"
#include "support/DicomElements.h"
#include "support/DicomTestSeries.h"
#include "support/TempDir.h"

namespace cardio {
namespace {

// A 5 x 4 slice whose first row is `pad` (stored bits) and the rest 1000 + n.
CtSlice paddedSlice(uint16_t pad) {
  CtSlice s;
  for (int n = 0; n < 20; ++n) s.stored.push_back(n < 5 ? pad : static_cast<uint16_t>(1000 + n));
  return s;
}

Volume load(const CtSlice& s, const TempDir& dir) {
  std::ofstream(dir.file("slice.dcm"), std::ios::binary) << s.bytes();
  return DicomSeriesReader::read(dir.file("slice.dcm")).series.phase(0).volume;
}

// Expected HU: padding in the first row, stored * slope + intercept elsewhere (by hand).
void expectPaddedFirstRow(const Volume& v, double slope, double intercept) {
  for (int n = 0; n < 20; ++n) {
    const int16_t hu = v.data()[n];
    if (n < 5)
      EXPECT_EQ(hu, kPaddingHu) << n;
    else
      EXPECT_EQ(hu, static_cast<int16_t>((1000 + n) * slope + intercept)) << n;
  }
}

TEST(DicomPadding, SignedMinus2000AsSs) {
  TempDir dir("dicom_padding");
  CtSlice s = paddedSlice(static_cast<uint16_t>(-2000));
  s.padding = static_cast<uint16_t>(-2000);
  expectPaddedFirstRow(load(s, dir), 1, -1024);
}

// GE writes the signed -2000 as US 63536.
TEST(DicomPadding, SignedMinus2000WrittenAsUs63536) {
  TempDir dir("dicom_padding");
  CtSlice s = paddedSlice(static_cast<uint16_t>(-2000));
  s.padding = 63536;
  s.paddingVr = "US";
  expectPaddedFirstRow(load(s, dir), 1, -1024);
}

TEST(DicomPadding, UnsignedZeroWithRescale) {
  TempDir dir("dicom_padding");
  CtSlice s = paddedSlice(0);
  s.signedPixels = false;
  s.padding = 0;
  s.paddingVr = "US";
  s.slope = "2";
  s.intercept = "-3000";
  expectPaddedFirstRow(load(s, dir), 2, -3000);
}

TEST(DicomPadding, RangeLimitPadsTheWholeRangeEitherWayRound) {
  TempDir dir("dicom_padding");
  CtSlice s = paddedSlice(7);
  s.signedPixels = false;
  s.paddingVr = "US";
  s.padding = 12;
  s.paddingLimit = 3;  // the limit may lie below the value
  s.stored[5] = 3;
  s.stored[6] = 13;
  const Volume v = load(s, dir);
  EXPECT_EQ(v.data()[0], kPaddingHu);
  EXPECT_EQ(v.data()[5], kPaddingHu);
  EXPECT_EQ(v.data()[6], 13 - 1024);
}

// Real HU never take the padding value: a value rescaled below int16 is clamped to -32767.
TEST(DicomPadding, ClampedValuesStayAboveThePaddingValue) {
  TempDir dir("dicom_padding");
  CtSlice s = paddedSlice(0);
  s.slope = "100";
  const Volume v = load(s, dir);
  EXPECT_EQ(v.data()[0], -1024);  // no padding declared: stored 0 is -1024 HU
  s.intercept = "-40000";
  EXPECT_EQ(load(s, dir).data()[0], -32767);
}

TEST(DicomPadding, HistogramLeavesPaddingOut) {
  TempDir dir("dicom_padding");
  CtSlice s = paddedSlice(static_cast<uint16_t>(-2000));
  s.padding = static_cast<uint16_t>(-2000);
  PhaseSeries series;
  series.add(load(s, dir), 0.0);
  const HuHistogram h(series, 8, -1024, 1024);
  EXPECT_EQ(h.total(), 15u);
  EXPECT_EQ(h.padding(), 5u);
  EXPECT_EQ(h.counts().front(), 0u);  // -32768 would have fallen into the lowest bin
}

}  // namespace
}  // namespace cardio

namespace cardio {
namespace {

// A phantom with a padded corner, exported in every vendor style and read back: padding is
// written as PixelPaddingValue (not as a stored HU that would read back clamped) and returns as
// padding, every other voxel exact.
TEST(DicomPadding, SurvivesExportAndImportInEveryStyle) {
  const PhaseSeries source = phantomSeries(2);
  PhaseSeries padded(source.rrIntervalMs());
  for (std::size_t k = 0; k < source.size(); ++k) {
    Volume v = source.phase(k).volume;
    for (int z = 0; z < 32; ++z)
      for (int y = 0; y < 6; ++y)
        for (int x = 0; x < 6 - y; ++x) v.at(x, y, z) = kPaddingHu;
    padded.add(std::move(v), source.phase(k).rrPercent);
  }
  for (const auto vendor : {DicomExportOptions::Vendor::Generic,
                            DicomExportOptions::Vendor::Siemens, DicomExportOptions::Vendor::Ge}) {
    TempDir dir("dicom_padding_roundtrip");
    const auto files =
        DicomSeriesWriter(DicomExportOptions::forVendor(vendor)).write(padded, dir.file("out"));
    const DicomScan scan = DicomFolderScan::scan(files.front());
    ASSERT_TRUE(scan.slices.at(0).padding) << "no PixelPaddingValue written";
    const DicomImport r = DicomSeriesReader::read(dir.file("out"));
    ASSERT_EQ(r.series.size(), 2u);
    for (std::size_t k = 0; k < 2; ++k)
      EXPECT_EQ(std::memcmp(r.series.phase(k).volume.data(), padded.phase(k).volume.data(),
                            padded.phase(k).volume.voxelCount() * sizeof(int16_t)),
                0)
          << "phase " << k << " of vendor " << static_cast<int>(vendor);
  }
}

}  // namespace
}  // namespace cardio
