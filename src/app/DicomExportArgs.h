#pragma once
// The DICOM export options `phantom --format dicom` and `export --dicom` share.
#include <set>
#include <string>

#include "ArgParser.h"
#include "io/dicom/DicomExportOptions.h"

namespace cardio {

// Valued options and flags to add to a command's ArgParser.
const std::set<std::string>& dicomExportValued();
const std::set<std::string>& dicomExportFlags();
DicomExportOptions dicomExportOptions(const ArgParser& args);
// Usage lines for them.
extern const char* const kDicomExportUsage;

}  // namespace cardio
