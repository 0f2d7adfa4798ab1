// `cardio4d import DICOM --out DIR [--series UID[,UID...]] [--format F] [--json]`: a scanner's
// DICOM export (a folder of any depth, or one file) to the 4D folder (manifest.json + one volume
// per phase) the rest of the program reads, saying what it found and which phase key it used.
#include <unistd.h>

#include <iostream>
#include <nlohmann/json.hpp>

#include "ArgParser.h"
#include "Command.h"
#include "DicomCandidateText.h"
#include "io/dicom/DicomSeriesReader.h"
#include "io/volume/SeriesLoader.h"

namespace cardio {
namespace {

const char* const kUsage =
    "usage: cardio4d import DICOM --out DIR [--series UID[,UID...]] [--resample-gaps]\n"
    "                       [--rectify-tilt] [--format F] [--json]\n\n"
    "Reads the DICOM images under DICOM (any sub-folder depth and file names; other files are\n"
    "ignored and counted), groups them into one 4D stack (phases as one series each or all in\n"
    "one), and writes DIR: manifest.json and one volume per phase, int16 HU, LPS geometry.\n"
    "  --series UIDS only the images of these SeriesInstanceUIDs (comma-separated). Without\n"
    "                it, images that would sit at one position in one phase (a BestDiast\n"
    "                reconstruction beside the phases, a copy under a new UID) split by series\n"
    "                into candidate studies; all are listed, the one with phase tags (most\n"
    "                phases, then most images) is loaded, and the reason is printed\n"
    "  --resample-gaps  resample uneven slice spacing (a missing slice, a gap) to the median\n"
    "                spacing with a warning, instead of refusing the study\n"
    "  --rectify-tilt   resample a gantry-tilted stack onto planes along the slice normal\n"
    "                (vtkDICOMCTRectifier) with a warning, instead of refusing the study\n"
    "  --format F    phase file format: mha (default), mhd, nrrd, nii, nii.gz\n"
    "  --json        print phases, the phase key used, geometry, warnings and file counts as\n"
    "                one JSON object\n";

nlohmann::json report(const DicomImport& r, const std::string& out) {
  const VolumeGeometry& g = r.series.geometry();
  nlohmann::json phases = nlohmann::json::array();
  for (const DicomPhaseReport& p : r.phases)
    phases.push_back({{"rr_percent", p.rrPercent},
                      {"slices", p.slices},
                      {"series_uids", p.seriesUids},
                      {"first_file", p.firstFile}});
  return {{"out", out},
          {"phase_key", r.key},
          {"phases", phases},
          {"rr_interval_ms", r.series.rrIntervalMs()},
          {"dimensions", g.dimensions},
          {"spacing_mm", g.spacing},
          {"origin_mm", g.origin},
          {"direction", g.direction},
          {"study_uid", r.studyUid},
          {"frame_of_reference_uid", r.frameOfReferenceUid},
          {"transfer_syntax_uid", r.transferSyntaxUid},
          {"stacks_found", r.stacksFound},
          {"candidates", candidatesJson(r)},
          {"candidate_reason", r.candidateReason},
          {"files", r.files},
          {"ignored_non_dicom_files", r.nonDicomFiles},
          {"ignored_dicom_without_image", r.nonImageDicomFiles},
          {"unreadable_files", r.unreadableFiles},
          {"warnings", r.warnings}};
}

void printText(const DicomImport& r, const std::string& out) {
  std::cout << "import: " << r.series.size() << " phase(s) of " << r.series.geometry().describe()
            << ", R-R " << r.series.rrIntervalMs() << " ms, phase key " << r.key << " -> " << out
            << "\n";
  for (const DicomPhaseReport& p : r.phases)
    std::cout << "  " << p.rrPercent << " %  " << p.slices << " slices  " << p.firstFile << "\n";
  std::cout << "  files " << r.files << ", ignored: " << r.nonDicomFiles << " not DICOM, "
            << r.nonImageDicomFiles << " DICOM without an image\n";
  printCandidates(r, std::cout);
  for (const std::string& w : r.warnings) std::cout << "  warning: " << w << "\n";
}

int runImport(const std::vector<std::string>& argv) {
  const ArgParser args(argv, {"out", "series", "format"},
                       {"json", "resample-gaps", "rectify-tilt"});
  if (args.helpRequested()) {
    std::cout << kUsage;
    return 0;
  }
  if (args.positionals().size() != 1)
    throw UsageError(std::string("import takes one DICOM folder or file\n") + kUsage);
  const auto out = args.value("out");
  if (!out || out->empty()) throw UsageError(std::string("--out DIR is required\n") + kUsage);
  DicomImportOptions options;
  if (const auto series = args.value("series")) options.seriesUids = seriesList(*series);
  options.resampleGaps = args.has("resample-gaps");
  options.rectifyTilt = args.has("rectify-tilt");
  // A progress line on a terminal only: redirected output stays one clean report.
  if (::isatty(STDERR_FILENO))
    options.progress = [](const char* stage, std::size_t done, std::size_t total) {
      std::cerr << "\rimport: " << stage << " " << done << " / " << total
                << (done == total && std::string(stage) == "pixels" ? "\n" : "   ") << std::flush;
    };
  const DicomImport r = DicomSeriesReader::read(args.positionals().front(), options);
  saveSeries(r.series, *out, args.value("format", "mha"));
  if (args.has("json"))
    std::cout << report(r, *out).dump() << "\n";
  else
    printText(r, *out);
  return 0;
}

}  // namespace

CARDIO4D_COMMAND("import", "read a DICOM study into a 4D folder", runImport);

}  // namespace cardio
