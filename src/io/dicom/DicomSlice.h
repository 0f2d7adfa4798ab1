#pragma once
// What the reader needs to know about one DICOM image plane (a single-frame file, or one frame
// of a multi-frame file), read from its header before any pixel is decoded.
#include <optional>
#include <string>
#include <utility>

#include "core/VolumeGeometry.h"

namespace cardio {

struct DicomSlice {
  std::string file;
  int frame = 0;   // frame within the file (0 for single-frame files)
  int frames = 1;  // NumberOfFrames of the file
  std::string studyUid, seriesUid, frameOfReferenceUid, sopClassUid, transferSyntaxUid;
  std::string seriesDescription, kernel;
  std::string patientName, patientId, studyId, studyDate, studyTime, studyDescription, accession;
  int seriesNumber = 0, instanceNumber = 0;
  double sliceThickness = 0.0;

  int rows = 0, columns = 0;
  double rowSpacing = 1.0, columnSpacing = 1.0;  // PixelSpacing: between rows, between columns
  bool hasPlane = false;                         // ImagePositionPatient and ImageOrientation
  Vec3 rowDirection{1, 0, 0}, columnDirection{0, 1, 0}, position{0, 0, 0};  // LPS
  // The largest rounding error of each ImagePositionPatient component as written: half a unit
  // of its last decimal (0.05 mm for "12.3"); 0 for planes not read from text.
  Vec3 positionRounding{0, 0, 0};

  double rescaleSlope = 1.0, rescaleIntercept = 0.0;
  int samplesPerPixel = 1, bitsAllocated = 16, bitsStored = 16, pixelRepresentation = 0;
  // PixelPaddingValue (0028,0120) to PixelPaddingRangeLimit (0028,0121), as stored values
  // (before rescale, signed or not per PixelRepresentation), low <= high; absent: no padding.
  std::optional<std::pair<long, long>> padding;
  bool hasPixelData = false;
  bool pixelDataTruncated = false;

  // The phase tags as found (empty when absent), in DicomPhaseKey's order of trust.
  std::optional<double> nominalPercent;     // NominalPercentageOfCardiacPhase (0020,9241)
  std::optional<double> triggerDelayMs;     // NominalCardiacTriggerDelayTime (0020,9153)
  std::optional<double> rrIntervalMs;       // RRIntervalTimeNominal (0020,9251)
  std::string scanOptions;                  // ScanOptions (0018,0022)
  std::optional<double> gePercent;          // GE's PctRpeakDelay (0045,xx33 GEMS_HELIOS_01)
  std::optional<double> triggerTimeMs;      // TriggerTime (0018,1060)
  int cardiacNumberOfImages = 0;            // CardiacNumberOfImages (0018,1090)
  std::optional<int> temporalPosition;      // TemporalPositionIdentifier (0020,0100)
  std::optional<double> nominalIntervalMs;  // NominalInterval (0018,1062)
  std::optional<double> heartRateBpm;       // HeartRate (0018,1088)

  // "file" or "file frame N" for messages.
  std::string name() const {
    return frames > 1 ? file + " frame " + std::to_string(frame + 1) : file;
  }
};

}  // namespace cardio
