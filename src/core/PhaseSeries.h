#pragma once
// A 4D cardiac series: N volumes of identical geometry, each at its position in the R-R interval
// (paper 3.6: ten phases equally spaced over one cardiac cycle).
#include <string>
#include <utility>
#include <vector>

#include "core/Volume.h"

namespace cardio {

// The DICOM identifiers of the study a series came from (DicomSeriesReader, kept by the 4D
// folder's manifest); all empty for a series that never was DICOM.
struct DicomUids {
  std::string study;                // StudyInstanceUID
  std::vector<std::string> series;  // SeriesInstanceUIDs of the phases, sorted, unique
  std::string frameOfReference;     // FrameOfReferenceUID
  bool empty() const { return study.empty() && series.empty() && frameOfReference.empty(); }
};

struct CardiacPhase {
  Volume volume;
  double rrPercent = 0.0;  // position in the R-R interval, 0 <= p < 100
};

class PhaseSeries {
 public:
  explicit PhaseSeries(double rrIntervalMs = 833.0);

  // Throws std::invalid_argument naming `source` if the geometry differs from phase 0's, or the
  // R-R position is outside [0, 100) or not after the previous phase's.
  void add(Volume volume, double rrPercent, const std::string& source = "phase");

  std::size_t size() const { return phases_.size(); }
  bool empty() const { return phases_.empty(); }
  const CardiacPhase& phase(std::size_t k) const { return phases_.at(k); }
  const VolumeGeometry& geometry() const;
  double rrIntervalMs() const { return rrIntervalMs_; }
  void setRrIntervalMs(double ms);
  // The two phases bracketing cardiac time `fraction` of R-R (wrapping from the last phase to
  // the first) and the blend weight of the second.
  struct Bracket {
    std::size_t first, second;
    double weight;
  };
  Bracket bracket(double fraction) const;
  const DicomUids& dicomUids() const { return dicomUids_; }
  void setDicomUids(DicomUids uids) { dicomUids_ = std::move(uids); }

 private:
  double rrIntervalMs_;
  std::vector<CardiacPhase> phases_;
  DicomUids dicomUids_;
};

}  // namespace cardio
