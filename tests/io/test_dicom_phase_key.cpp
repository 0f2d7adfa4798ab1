// DicomPhaseKey on header values as scanners write them: the order of trust, each key's
// conversion to percent of R-R, and the R-R interval's sources.
#include <gtest/gtest.h>

#include "io/dicom/DicomPhaseKey.h"

namespace cardio {
namespace {

std::vector<DicomSlice> slices(int phases, void (*tag)(DicomSlice&, int phase)) {
  std::vector<DicomSlice> out;
  for (int k = 0; k < phases; ++k) {
    DicomSlice s;
    tag(s, k);
    out.push_back(s);
  }
  return out;
}

TEST(DicomPhaseKey, ScanOptionsPercent) {
  EXPECT_EQ(DicomPhaseKey::scanOptionsPercent("TP30PC0965"), 30.0);
  EXPECT_EQ(DicomPhaseKey::scanOptionsPercent("FAST\\TP72.5PC"), 72.5);
  EXPECT_EQ(DicomPhaseKey::scanOptionsPercent("TP0PC"), 0.0);
  EXPECT_FALSE(DicomPhaseKey::scanOptionsPercent("HELICAL"));
  EXPECT_FALSE(DicomPhaseKey::scanOptionsPercent("TPPC"));
  EXPECT_FALSE(DicomPhaseKey::scanOptionsPercent("TP12.PC"));
  EXPECT_EQ(DicomPhaseKey::scanOptionsPercent("TPX\\TP40PC"), 40.0);
}

TEST(DicomPhaseKey, NominalPercentageWinsOverEveryOtherKey) {
  const auto a = DicomPhaseKey::assign(slices(3, [](DicomSlice& s, int k) {
    s.nominalPercent = 10.0 * k;
    s.scanOptions = "TP" + std::to_string(50 + k) + "PC";
    s.triggerTimeMs = 99.0 * k;
    s.cardiacNumberOfImages = 3;
    s.temporalPosition = 7 - k;
  }));
  EXPECT_EQ(a.key.rfind("NominalPercentageOfCardiacPhase", 0), 0u);
  EXPECT_EQ(a.slicePercent, (std::vector<double>{0, 10, 20}));
}

TEST(DicomPhaseKey, TriggerDelayOverRrInterval) {
  const auto a = DicomPhaseKey::assign(slices(2, [](DicomSlice& s, int k) {
    s.triggerDelayMs = 200.0 + 300.0 * k;
    s.rrIntervalMs = 1000.0;
    s.triggerTimeMs = 1.0;  // less trusted
    s.cardiacNumberOfImages = 2;
  }));
  EXPECT_EQ(a.key.rfind("NominalCardiacTriggerDelayTime", 0), 0u);
  EXPECT_EQ(a.slicePercent, (std::vector<double>{20, 50}));
  EXPECT_EQ(a.rrIntervalMs, 1000.0);
}

TEST(DicomPhaseKey, ScanOptionsBeforeTriggerTime) {
  const auto a = DicomPhaseKey::assign(slices(2, [](DicomSlice& s, int k) {
    s.scanOptions = k ? "TP75PC0965" : "TP5PC0965";
    s.triggerTimeMs = 100.0 * k;
    s.cardiacNumberOfImages = 2;
    s.heartRateBpm = 60;
  }));
  EXPECT_EQ(a.key.rfind("ScanOptions", 0), 0u);
  EXPECT_EQ(a.slicePercent, (std::vector<double>{5, 75}));
  EXPECT_EQ(a.rrIntervalMs, 1000.0);  // 60000 / HeartRate
}

TEST(DicomPhaseKey, TriggerTimeNeedsMoreThanOneCardiacImage) {
  const auto one = DicomPhaseKey::assign(slices(2, [](DicomSlice& s, int k) {
    s.triggerTimeMs = 100.0 * k;
    s.cardiacNumberOfImages = 1;
    s.nominalIntervalMs = 800;
  }));
  EXPECT_EQ(one.key, "none");
  const auto ten = DicomPhaseKey::assign(slices(2, [](DicomSlice& s, int k) {
    s.triggerTimeMs = 80.0 * 4 * k;  // 0 and 40 % of 800 ms
    s.cardiacNumberOfImages = 10;
    s.nominalIntervalMs = 800;
  }));
  EXPECT_EQ(ten.key.rfind("TriggerTime", 0), 0u);
  EXPECT_EQ(ten.slicePercent, (std::vector<double>{0, 40}));
}

// An integer NominalInterval puts trigger times a fraction of a percent off the 100 k / N grid.
TEST(DicomPhaseKey, TriggerTimesSnapToTheCardiacImagesGrid) {
  const auto a = DicomPhaseKey::assign(slices(4, [](DicomSlice& s, int k) {
    s.triggerTimeMs = 833.3333 * k / 4;
    s.cardiacNumberOfImages = 4;
    s.nominalIntervalMs = 833;
  }));
  EXPECT_EQ(a.slicePercent, (std::vector<double>{0, 25, 50, 75}));
  const auto off = DicomPhaseKey::assign(slices(2, [](DicomSlice& s, int k) {
    s.triggerTimeMs = 330.0 * k;  // 33 % is far from the 0/50 grid: kept
    s.cardiacNumberOfImages = 2;
    s.nominalIntervalMs = 1000;
  }));
  EXPECT_EQ(off.slicePercent, (std::vector<double>{0, 33}));
}

TEST(DicomPhaseKey, TemporalPositionsAreEquallySpacedWithAWarning) {
  const auto a = DicomPhaseKey::assign(slices(4, [](DicomSlice& s, int k) {
    s.temporalPosition = 10 + 2 * (3 - k);  // order given by the identifier, not the files
  }));
  EXPECT_EQ(a.key.rfind("TemporalPositionIdentifier", 0), 0u);
  EXPECT_EQ(a.slicePercent, (std::vector<double>{75, 50, 25, 0}));
  EXPECT_EQ(a.warnings.size(), 1u);
  EXPECT_FALSE(a.rrIntervalMs);
}

// A key only counts when every slice carries it: a partial one falls through to the next.
TEST(DicomPhaseKey, PartialKeyFallsThrough) {
  const auto a = DicomPhaseKey::assign(slices(3, [](DicomSlice& s, int k) {
    if (k != 1) s.nominalPercent = 10.0 * k;
    s.temporalPosition = k + 1;
  }));
  EXPECT_EQ(a.key.rfind("TemporalPositionIdentifier", 0), 0u);
}

}  // namespace
}  // namespace cardio
