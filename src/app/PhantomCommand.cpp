// `cardio4d phantom --out DIR [options]`: writes the analytic beating heart as a 4D folder (one
// volume per phase + manifest.json) and its exact ground truth (truth.json).
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "ArgParser.h"
#include "Command.h"
#include "core/phantom/HeartPhantom.h"
#include "DicomExportArgs.h"
#include "io/dicom/DicomSeriesWriter.h"
#include "io/volume/SeriesFile.h"
#include "io/volume/VolumeFile.h"

namespace cardio {
namespace {

const char* const kUsage =
    "usage: cardio4d phantom --out DIR [--size N] [--dims XxYxZ] [--spacing AxBxC]\n"
    "                        [--phases N] [--hr BPM] [--ef F] [--noise S] [--seed N]\n"
    "                        [--lvot open|closed] [--format mha|mhd|nrrd|nii|nii.gz|dicom]\n"
    "                        [DICOM options] [--json]\n\n"
    "Writes the built-in 4D heart phantom to DIR: manifest.json, one volume per phase\n"
    "(phase_00.mha ...) and truth.json (chamber volumes per phase, ejection fraction).\n"
    "  --size N         N^3 voxels over a 200 mm field of view (default 192)\n"
    "  --dims XxYxZ     voxels per axis instead of --size\n"
    "  --spacing AxBxC  voxel spacing in mm (default: 200 mm / size)\n"
    "  --phases N       phases over one R-R interval (default 10)\n"
    "  --hr BPM         heart rate (default 72)\n"
    "  --ef F           LV ejection fraction, 0.6 or 60 (default 0.6)\n"
    "  --noise S        Gaussian noise sigma in HU (default 15)\n"
    "  --seed N         noise seed (default 1)\n"
    "  --lvot open      join the LV outflow tract to the aorta during ejection (default closed)\n"
    "  --format F       phase file format (default mha); dicom writes classic CT slices\n"
    "                   (DICOM options below) and truth.json instead of the 4D folder\n"
    "  --json           print the summary as one JSON object\n"
    "DICOM options (--format dicom):\n";

// The command-line options map one to one onto the `phantom:` keys, so PhantomOptions::parse
// validates both the same way.
std::string phantomSpec(const ArgParser& args) {
  std::string spec;
  for (const char* key : {"size", "dims", "spacing", "phases", "hr", "ef", "noise", "seed", "lvot"})
    if (const auto v = args.value(key))
      spec += (spec.empty() ? "" : ",") + std::string(key) + "=" + *v;
  return spec;
}

void writeText(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  out << text << "\n";
  if (!out.flush()) throw std::invalid_argument(path + ": cannot write");
}

int runPhantom(const std::vector<std::string>& argv) {
  std::set<std::string> valued{"out", "size",  "dims", "spacing", "phases", "hr",
                               "ef",  "noise", "seed", "lvot",    "format"};
  valued.insert(dicomExportValued().begin(), dicomExportValued().end());
  std::set<std::string> flags{"json"};
  flags.insert(dicomExportFlags().begin(), dicomExportFlags().end());
  const ArgParser args(argv, valued, flags);
  if (args.helpRequested()) {
    std::cout << kUsage << kDicomExportUsage;
    return 0;
  }
  if (!args.positionals().empty())
    throw UsageError("unexpected argument '" + args.positionals().front() + "'\n" + kUsage);
  const auto out = args.value("out");
  if (!out || out->empty()) throw UsageError(std::string("--out DIR is required\n") + kUsage);
  if (std::filesystem::exists(*out) && !std::filesystem::is_directory(*out))
    throw std::invalid_argument(*out + ": exists and is not a folder");
  const bool dicom = args.value("format", "mha") == "dicom";
  const VolumeFormat format =
      dicom ? VolumeFormat::MetaImage : VolumeFile::parseFormat(args.value("format", "mha"));
  const DicomExportOptions dicomOptions = dicomExportOptions(args);

  const HeartPhantom phantom(PhantomOptions::parse(phantomSpec(args)));
  const PhaseSeries series = phantom.generate();
  std::vector<std::string> files = dicom ? DicomSeriesWriter(dicomOptions).write(series, *out)
                                         : SeriesFile::writeFolder(series, *out, format);
  const std::string formatName = dicom ? "dicom" : VolumeFile::extension(format);
  const PhantomTruth truth = phantom.truth();
  const std::string truthPath = (std::filesystem::path(*out) / "truth.json").string();
  writeText(truthPath, truth.toJson());
  files.push_back(truthPath);

  const VolumeGeometry& g = series.geometry();
  const PhantomOptions& o = phantom.options();
  if (args.has("json")) {
    nlohmann::json j = {{"out", *out},
                        {"phases", series.size()},
                        {"dimensions", g.dimensions},
                        {"spacing_mm", g.spacing},
                        {"format", formatName},
                        {"heart_rate_bpm", o.heartRateBpm},
                        {"rr_interval_ms", series.rrIntervalMs()},
                        {"ejection_fraction", truth.ejectionFraction},
                        {"noise_sigma_hu", o.noiseSigmaHu},
                        {"seed", o.seed},
                        {"files", files}};
    std::cout << j.dump() << "\n";
  } else {
    std::ostringstream s;
    s << "phantom: " << series.size() << " phases of " << g.describe() << ", HR " << o.heartRateBpm
      << " bpm (R-R " << series.rrIntervalMs() << " ms), EF " << truth.ejectionFraction << " -> "
      << *out << " (";
    if (dicom)
      s << files.size() - 1 << " DICOM files, truth.json)";
    else
      s << "manifest.json, " << series.size() << " x ." << formatName << ", truth.json)";
    std::cout << s.str() << "\n";
  }
  return 0;
}

}  // namespace

CARDIO4D_COMMAND("phantom", "write the 4D heart phantom and its ground truth", runPhantom);

}  // namespace cardio
