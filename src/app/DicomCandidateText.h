#pragma once
// The candidate studies a DICOM import found, as `import` and `info` print them (text and JSON),
// and the `--series UID[,UID...]` list.
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "io/dicom/DicomSeriesReader.h"

namespace cardio {

// [{"loaded", "series_uids", "series_descriptions", "phases", "images", "phase_key", "columns",
// "rows"}, ...], the loaded one first.
nlohmann::json candidatesJson(const DicomImport& r);
// Nothing when only one candidate was found.
void printCandidates(const DicomImport& r, std::ostream& out);
// Throws UsageError on an empty UID.
std::vector<std::string> seriesList(const std::string& option);

}  // namespace cardio
