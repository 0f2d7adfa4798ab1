#pragma once
// How DicomSeriesWriter lays a 4D series out as classic CT slices: one series per phase or one
// in all, which phase tags it fills, and the vendor habits a reader must cope with.
#include <cstdint>
#include <string>

namespace cardio {

struct DicomExportOptions {
  enum class Layout { PerPhase, Single };
  // Siemens-like: one series per phase, ScanOptions "TP<pct>PC" the only phase tag, unsigned
  // pixels with intercept -1024. GE-like: one series, 0020,9241, shuffled instance numbers and
  // random file names without extension. Generic: every standard phase tag, signed pixels.
  enum class Vendor { Generic, Siemens, Ge };
  // Phase tags, or-ed together.
  enum PhaseTag : unsigned {
    kNominalPercentage = 1u << 0,  // NominalPercentageOfCardiacPhase (0020,9241)
    kTriggerTime = 1u << 1,        // TriggerTime (0018,1060) + CardiacNumberOfImages (0018,1090)
    kScanOptions = 1u << 2,        // ScanOptions (0018,0022) "TP<pct>PC" (Siemens)
    kTemporalPosition = 1u << 3,   // TemporalPositionIdentifier (0020,0100) + count (0020,0105)
    // A Cardiac Synchronization Sequence (0018,9118) item: NominalCardiacTriggerDelayTime
    // (0020,9153) and RRIntervalTimeNominal (0020,9251), as Enhanced CT carries per frame.
    kTriggerDelay = 1u << 4,
  };

  Layout layout = Layout::PerPhase;
  Vendor vendor = Vendor::Generic;
  unsigned phaseTags = kNominalPercentage | kTriggerTime | kTemporalPosition;
  bool perSliceIntercept = false;  // RescaleIntercept changes from slice to slice
  bool feetFirst = false;          // PatientPosition FFS, instance numbers run from the last slice
  std::uint32_t seed = 1;          // shuffles and random names (GE style)
  // A tilted gantry: each slice shifted by tan(tilt) x spacing along the column direction as
  // the stack advances (GantryDetectorTilt 0018,1120), the planes' orientation unchanged.
  double gantryTiltDegrees = 0.0;

  // The vendor's layout, phase tags and habits; the caller may override them afterwards.
  static DicomExportOptions forVendor(Vendor vendor);
  // "generic", "siemens", "ge"; "per-phase", "single"; a comma list of "percent", "trigger",
  // "scan-options", "temporal", "trigger-delay". Throw std::invalid_argument naming the bad word.
  static Vendor parseVendor(const std::string& word);
  static Layout parseLayout(const std::string& word);
  static unsigned parsePhaseTags(const std::string& list);
  // Throws std::invalid_argument when the combination contradicts the vendor style.
  void validate() const;
};

}  // namespace cardio
