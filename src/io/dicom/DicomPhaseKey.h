#pragma once
// Which cardiac phase each slice of a study belongs to, from the tags scanners write, in this
// order of trust (nominal values only: acquisition and content times drift within a phase and
// grouping by them makes stair-step artefacts):
//   1. NominalPercentageOfCardiacPhase (0020,9241), root or per-frame;
//   2. NominalCardiacTriggerDelayTime (0020,9153) over the R-R interval;
//   3. Siemens' ScanOptions "TP<pct>PC..." (TP30PC0965 is 30 %);
//   4. GE's private PctRpeakDelay (0045,xx33, creator GEMS_HELIOS_01), a percent of R-R;
//   5. TriggerTime (0018,1060) with CardiacNumberOfImages (0018,1090) > 1, over the R-R interval;
//   6. TemporalPositionIdentifier (0020,0100), phases equally spaced.
// The first key every slice carries wins. The R-R interval comes from RRIntervalTimeNominal,
// NominalInterval or 60000 / HeartRate.
#include <optional>
#include <string>
#include <vector>

#include "io/dicom/DicomSlice.h"

namespace cardio {

struct DicomPhaseAssignment {
  std::string key;                   // "none" when no key: a single phase
  std::vector<double> slicePercent;  // one per slice, in [0, 100]
  std::optional<double> rrIntervalMs;
  std::vector<std::string> warnings;
};

class DicomPhaseKey {
 public:
  static DicomPhaseAssignment assign(const std::vector<const DicomSlice*>& slices);
  static DicomPhaseAssignment assign(const std::vector<DicomSlice>& slices);
  // "TP30PC0965" -> 30; empty when the text holds no TP<number>PC.
  static std::optional<double> scanOptionsPercent(const std::string& scanOptions);
};

}  // namespace cardio
