// A rendered image as a DICOM Secondary Capture filed in its source study: same patient and
// study identifiers, RGB pixels top row first, and an import of the study beside it still
// loads the CT (the capture is reported, not mixed in).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "io/dicom/DicomFolderScan.h"
#include "io/dicom/DicomSecondaryCapture.h"
#include "io/dicom/DicomSeriesReader.h"
#include "io/dicom/DicomSeriesWriter.h"
#include "support/DicomTestSeries.h"
#include "support/TempDir.h"

namespace cardio {
namespace {

TEST(DicomSecondaryCapture, FiledInTheSourceStudyWithTopDownRgb) {
  TempDir dir("dicom_sc");
  DicomSeriesWriter(DicomExportOptions()).write(phantomSeries(2), dir.file("study"));
  const DicomSlice study = DicomSecondaryCapture::studyOf(dir.file("study"));

  RgbaImage image(5, 4);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 5; ++x) {
      float* p = image.pixel(x, y);
      p[0] = x / 4.0f;
      p[1] = y / 3.0f;
      p[2] = 0.5f;
      p[3] = 1.0f;
    }
  const std::string sc = dir.file("study/capture.dcm");
  DicomSecondaryCapture::write(image, sc, study, "cardio4d render");

  const DicomScan scan = DicomFolderScan::scan(sc);
  ASSERT_EQ(scan.slices.size(), 1u);
  const DicomSlice& s = scan.slices.front();
  EXPECT_EQ(s.sopClassUid, "1.2.840.10008.5.1.4.1.1.7");  // Secondary Capture Image Storage
  EXPECT_EQ(s.studyUid, study.studyUid);
  EXPECT_EQ(s.patientName, "Phantom^Cardiac");
  EXPECT_EQ(s.patientId, study.patientId);
  EXPECT_NE(s.seriesUid, study.seriesUid);
  EXPECT_EQ(s.seriesDescription, "cardio4d render");
  EXPECT_EQ(s.samplesPerPixel, 3);
  EXPECT_EQ(s.rows, 4);
  EXPECT_EQ(s.columns, 5);

  // Native RGB, interleaved: the file ends with the 60 pixel bytes, top row first.
  std::ifstream in(sc, std::ios::binary);
  const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  const std::string pixels = bytes.substr(bytes.size() - 60);
  auto at = [&](int x, int row, int c) {
    return static_cast<unsigned char>(pixels[3 * (row * 5 + x) + c]);
  };
  EXPECT_EQ(at(0, 0, 0), 0);    // top-left: x = 0 ...
  EXPECT_EQ(at(0, 0, 1), 255);  // ... y = 3 (the top row of a bottom-up RgbaImage)
  EXPECT_EQ(at(0, 0, 2), 128);
  EXPECT_EQ(at(4, 3, 0), 255);  // bottom-right: x = 4, y = 0
  EXPECT_EQ(at(4, 3, 1), 0);
  EXPECT_EQ(at(2, 1, 1), 170);  // y = 2: 2/3 of 255

  const DicomImport r = DicomSeriesReader::read(dir.file("study"));
  EXPECT_EQ(r.series.size(), 2u);
  EXPECT_EQ(r.stacksFound, 2u);
  ASSERT_FALSE(r.warnings.empty());
  EXPECT_NE(r.warnings[0].find("cardio4d render"), std::string::npos) << r.warnings[0];
}

}  // namespace
}  // namespace cardio
