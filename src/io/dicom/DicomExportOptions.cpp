#include "io/dicom/DicomExportOptions.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace cardio {

DicomExportOptions DicomExportOptions::forVendor(Vendor vendor) {
  DicomExportOptions o;
  o.vendor = vendor;
  if (vendor == Vendor::Siemens) o.phaseTags = kScanOptions;
  if (vendor == Vendor::Ge) {
    o.layout = Layout::Single;
    o.phaseTags = kNominalPercentage;
  }
  return o;
}

void DicomExportOptions::validate() const {
  if (vendor == Vendor::Siemens && layout != Layout::PerPhase)
    throw std::invalid_argument(
        "the Siemens style writes one series per phase (--layout per-phase)");
  if (!phaseTags) throw std::invalid_argument("no DICOM phase tag selected");
  if (!(std::abs(gantryTiltDegrees) < 45))
    throw std::invalid_argument("gantry tilt must be within -45..45 degrees");
}

DicomExportOptions::Vendor DicomExportOptions::parseVendor(const std::string& word) {
  if (word == "generic") return Vendor::Generic;
  if (word == "siemens") return Vendor::Siemens;
  if (word == "ge") return Vendor::Ge;
  throw std::invalid_argument("unknown DICOM vendor style '" + word + "' (generic, siemens or ge)");
}

DicomExportOptions::Layout DicomExportOptions::parseLayout(const std::string& word) {
  if (word == "per-phase") return Layout::PerPhase;
  if (word == "single") return Layout::Single;
  throw std::invalid_argument("unknown DICOM layout '" + word + "' (per-phase or single)");
}

unsigned DicomExportOptions::parsePhaseTags(const std::string& list) {
  unsigned tags = 0;
  std::istringstream in(list);
  for (std::string word; std::getline(in, word, ',');) {
    if (word == "percent")
      tags |= kNominalPercentage;
    else if (word == "trigger")
      tags |= kTriggerTime;
    else if (word == "scan-options")
      tags |= kScanOptions;
    else if (word == "temporal")
      tags |= kTemporalPosition;
    else if (word == "trigger-delay")
      tags |= kTriggerDelay;
    else
      throw std::invalid_argument("unknown DICOM phase tag '" + word +
                                  "' (percent, trigger, scan-options, temporal, trigger-delay)");
  }
  if (!tags) throw std::invalid_argument("no DICOM phase tag given");
  return tags;
}

}  // namespace cardio
