// Enhanced CT (multi-frame, per-frame functional groups), which vtk-dicom does not write: a
// small file is built here byte by byte (explicit VR little endian) holding two cardiac phases
// of 6 slices each, frames interleaved out of order, each frame's position and phase only in
// its Per-frame Functional Groups item, orientation, spacing and rescale in the Shared one. The
// reader must take every frame's own attributes: right phases, right order, right voxels.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>

#include "io/dicom/DicomSeriesReader.h"
#include "support/DicomElements.h"
#include "support/TempDir.h"

namespace cardio {
namespace {

constexpr int kCols = 5, kRows = 4, kSlices = 6, kPhases = 2;
constexpr double kRr = 900.0;

// Stored value of voxel (i, j) of slice k in phase p (HU = stored - 1024).
int16_t stored(int p, int k, int j, int i) {
  return static_cast<int16_t>(1000 + 300 * p + 40 * k + 7 * j + i);
}

std::string enhancedCtFile() {
  const char* sop = "1.2.840.10008.5.1.4.1.1.2.1";  // Enhanced CT Image Storage
  Elements orientation, measures, transform, shared;
  orientation.text(0x0020, 0x0037, "DS", "1\\0\\0\\0\\1\\0");
  measures.text(0x0018, 0x0050, "DS", "2.5").text(0x0028, 0x0030, "DS", "0.75\\0.5");
  transform.text(0x0028, 0x1052, "DS", "-1024")
      .text(0x0028, 0x1053, "DS", "1")
      .text(0x0028, 0x1054, "LO", "HU");
  shared.sequence(0x0020, 0x9116, {orientation})
      .sequence(0x0028, 0x9110, {measures})
      .sequence(0x0028, 0x9145, {transform});

  // Frames out of order: slice order reversed, phases interleaved.
  std::vector<Elements> perFrame;
  std::vector<int16_t> pixels;
  for (int k = kSlices - 1; k >= 0; --k)
    for (int p = 0; p < kPhases; ++p) {
      Elements sync, position, frame;
      sync.fd(0x0020, 0x9153, p * 0.5 * kRr).fl(0x0020, 0x9241, 50.0f * p).fd(0x0020, 0x9251, kRr);
      position.text(0x0020, 0x0032, "DS",
                    "-10\\20\\" + std::to_string(30.0 + 2.5 * k).substr(0, 5));
      frame.sequence(0x0018, 0x9118, {sync}).sequence(0x0020, 0x9113, {position});
      perFrame.push_back(frame);
      for (int j = 0; j < kRows; ++j)
        for (int i = 0; i < kCols; ++i) pixels.push_back(stored(p, k, j, i));
    }
  Elements body;
  body.text(0x0008, 0x0016, "UI", sop)
      .text(0x0008, 0x0018, "UI", "1.2.3.4.5.6.7")
      .text(0x0008, 0x0060, "CS", "CT")
      .text(0x0020, 0x000d, "UI", "1.2.3.4.1")
      .text(0x0020, 0x000e, "UI", "1.2.3.4.2")
      .text(0x0020, 0x0052, "UI", "1.2.3.4.3")
      .us(0x0028, 0x0002, 1)
      .text(0x0028, 0x0004, "CS", "MONOCHROME2")
      .text(0x0028, 0x0008, "IS", std::to_string(kSlices * kPhases))
      .us(0x0028, 0x0010, kRows)
      .us(0x0028, 0x0011, kCols)
      .us(0x0028, 0x0100, 16)
      .us(0x0028, 0x0101, 16)
      .us(0x0028, 0x0102, 15)
      .us(0x0028, 0x0103, 1)
      .sequence(0x5200, 0x9229, {shared})
      .sequence(0x5200, 0x9230, perFrame)
      .pixels(pixels);
  return part10(sop, "1.2.3.4.5.6.7", body);
}

TEST(DicomEnhancedCt, PerFrameGroupsGivePhasesPositionsAndVoxels) {
  TempDir dir("dicom_enhanced");
  const std::string file = dir.file("enhanced.dcm");
  std::ofstream(file, std::ios::binary) << enhancedCtFile();
  const DicomImport r = DicomSeriesReader::read(file);
  EXPECT_EQ(r.key.rfind("NominalPercentageOfCardiacPhase", 0), 0u) << r.key;
  ASSERT_EQ(r.series.size(), 2u);
  EXPECT_DOUBLE_EQ(r.series.phase(1).rrPercent, 50.0);
  EXPECT_DOUBLE_EQ(r.series.rrIntervalMs(), kRr);
  EXPECT_EQ(r.multiFrameDecodes, 1u);  // once for both phases
  const VolumeGeometry& g = r.series.geometry();
  EXPECT_EQ(g.dimensions, (std::array<int, 3>{kCols, kRows, kSlices}));
  EXPECT_DOUBLE_EQ(g.spacing[0], 0.5);
  EXPECT_DOUBLE_EQ(g.spacing[1], 0.75);
  EXPECT_DOUBLE_EQ(g.spacing[2], 2.5);
  EXPECT_EQ(g.origin, (Vec3{-10.0, 20.0, 30.0}));
  std::size_t wrong = 0;
  for (int p = 0; p < kPhases; ++p)
    for (int k = 0; k < kSlices; ++k)
      for (int j = 0; j < kRows; ++j)
        for (int i = 0; i < kCols; ++i)
          wrong += r.series.phase(p).volume.at(i, j, k) != stored(p, k, j, i) - 1024;
  EXPECT_EQ(wrong, 0u);
}

}  // namespace
}  // namespace cardio
