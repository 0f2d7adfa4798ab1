// `cardio4d export INPUT --dicom DIR [DICOM options] [--json]`: any series the loader reads,
// written as classic CT DICOM slices that scanners' viewers (and `cardio4d import`) group back
// into phases.
#include <iostream>
#include <nlohmann/json.hpp>
#include <set>

#include "ArgParser.h"
#include "Command.h"
#include "DicomExportArgs.h"
#include "io/DicomSeriesWriter.h"
#include "io/SeriesLoader.h"

namespace cardio {
namespace {

const char* const kUsage =
    "usage: cardio4d export INPUT --dicom DIR [DICOM options] [--json]\n\n"
    "Writes INPUT (a 4D folder, a volume file, DICOM or phantom:[key=value,...]) to DIR as\n"
    "classic CT Image Storage files, one slice per file, phases tagged the standard way\n"
    "(NominalPercentageOfCardiacPhase, TriggerTime, CardiacNumberOfImages, NominalInterval,\n"
    "HeartRate) or the vendor's, direction matrix kept (LPS).\n"
    "  --json              print the summary as one JSON object\n";

int runExport(const std::vector<std::string>& argv) {
  std::set<std::string> valued{"dicom"};
  valued.insert(dicomExportValued().begin(), dicomExportValued().end());
  std::set<std::string> flags{"json"};
  flags.insert(dicomExportFlags().begin(), dicomExportFlags().end());
  const ArgParser args(argv, valued, flags);
  if (args.helpRequested()) {
    std::cout << kUsage << kDicomExportUsage;
    return 0;
  }
  if (args.positionals().size() != 1)
    throw UsageError(std::string("export takes one INPUT\n") + kUsage);
  const auto out = args.value("dicom");
  if (!out || out->empty()) throw UsageError(std::string("--dicom DIR is required\n") + kUsage);
  const DicomExportOptions options = dicomExportOptions(args);
  const PhaseSeries series = loadSeries(args.positionals().front());
  const std::vector<std::string> files = DicomSeriesWriter(options).write(series, *out);
  if (args.has("json")) {
    const nlohmann::json j = {{"input", args.positionals().front()},
                              {"out", *out},
                              {"phases", series.size()},
                              {"slices_per_phase", series.geometry().dimensions[2]},
                              {"files", files.size()}};
    std::cout << j.dump() << "\n";
  } else {
    std::cout << "export: " << series.size() << " phases of " << series.geometry().describe()
              << " -> " << *out << " (" << files.size() << " DICOM files)\n";
  }
  return 0;
}

}  // namespace

CARDIO4D_COMMAND("export", "write a series as DICOM CT slices", runExport);

}  // namespace cardio
