// `cardio4d export INPUT --dicom DIR [DICOM options] [--json]`: any series the loader reads,
// written as classic CT DICOM slices that scanners' viewers (and `cardio4d import`) group back
// into phases.
#include <iostream>
#include <nlohmann/json.hpp>
#include <set>

#include "ArgParser.h"
#include "Command.h"
#include "DicomExportArgs.h"
#include "io/dicom/DicomSecondaryCapture.h"
#include "io/dicom/DicomSeriesWriter.h"
#include "io/export/ImageFile.h"
#include "io/volume/SeriesLoader.h"

namespace cardio {
namespace {

const char* const kUsage =
    "usage: cardio4d export INPUT --dicom DIR [DICOM options] [--json]\n"
    "       cardio4d export IMAGE.png|.exr --secondary-capture --dicom FILE.dcm [--study DICOM]\n"
    "                       [--description TEXT]\n\n"
    "Writes INPUT (a 4D folder, a volume file, DICOM or phantom:[key=value,...]) to DIR as\n"
    "classic CT Image Storage files, one slice per file, phases tagged the standard way\n"
    "(NominalPercentageOfCardiacPhase, TriggerTime, CardiacNumberOfImages, NominalInterval,\n"
    "HeartRate) or the vendor's, direction matrix kept (LPS). With --secondary-capture, a\n"
    "rendered image (cardio4d render's output) becomes one Secondary Capture file, filed in the\n"
    "study of the DICOM files under --study (patient and study identifiers), else a new study.\n"
    "  --description TEXT  the capture's SeriesDescription (default \"cardio4d render\")\n"
    "  --json              print the summary as one JSON object\n";

int runSecondaryCapture(const ArgParser& args, const std::string& out) {
  const std::string input = args.positionals().front();
  const RgbaImage image = readImage(input);
  const auto studyPath = args.value("study");
  const DicomSlice study = studyPath ? DicomSecondaryCapture::studyOf(*studyPath) : DicomSlice();
  DicomSecondaryCapture::write(image, out, study, args.value("description", "cardio4d render"));
  if (args.has("json"))
    std::cout << nlohmann::json{{"input", input},
                                {"out", out},
                                {"width", image.width()},
                                {"height", image.height()},
                                {"study_uid", study.studyUid}}
                     .dump()
              << "\n";
  else
    std::cout << "export: " << input << " (" << image.width() << "x" << image.height() << ") -> "
              << out << " (Secondary Capture"
              << (studyPath ? ", study of " + *studyPath : std::string(", new study")) << ")\n";
  return 0;
}

int runExport(const std::vector<std::string>& argv) {
  std::set<std::string> valued{"dicom", "study", "description"};
  valued.insert(dicomExportValued().begin(), dicomExportValued().end());
  std::set<std::string> flags{"json", "secondary-capture"};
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
  if (args.has("secondary-capture")) return runSecondaryCapture(args, *out);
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
