// `cardio4d report INPUT --out F.html [--chamber lv|rv] [--seed x,y,z]`: a one-page HTML
// summary of the study (io/export/StudyReport): identifiers, a 3D picture of the heart at
// end-diastole, the ventricular function as `cardio4d function` measures it, its volume curve, and
// the measurements of the study's workspace (src/app/ReportMeasurements).
#include <chrono>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>

#include <unistd.h>

#include "ArgParser.h"
#include "ChamberAnalysis.h"
#include "Command.h"
#include "NanOption.h"
#include "ReportMeasurements.h"
#include "SizeOption.h"
#include "StudyName.h"
#include "ViewHeadless.h"
#include "io/dicom/DicomFolderScan.h"
#include "io/export/ImageFile.h"
#include "io/volume/SeriesLoader.h"
#include "io/export/StudyReport.h"
#include "io/export/WorkspaceFile.h"
#include "render/CardiacScene.h"
#include "render/SceneSnapshot.h"

namespace cardio {
namespace {

namespace fs = std::filesystem;

const char* const kUsage =
    "usage: cardio4d report INPUT --out F.html [--chamber lv|rv] [--seed x,y,z]\n"
    "                [--size WxH] [--mapper hwrc|softrc|vtk-gpu] [--nan replace|refuse]\n"
    "                [--workspace FILE.json]\n"
    "A one-page, self-contained HTML report (images embedded; prints on one A4 page): the\n"
    "study's identifiers (for DICOM the patient and study fields), geometry and phases, a 3D\n"
    "picture at end-diastole, EDV/ESV/SV/EF with threshold and seed as `cardio4d function`\n"
    "measures them, and the volume curve over R-R. Where no chamber is found the report says\n"
    "why instead of giving numbers. The measurements of the study's workspace follow, ROI\n"
    "statistics computed from the study at the measurement's phase (all-phases ROIs: at the\n"
    "workspace's shown phase).\n"
    "  --chamber lv|rv  the ventricle (default lv)\n"
    "  --seed x,y,z     a point in the chamber, mm (default: found as `function` finds it)\n"
    "  --size WxH       the 3D picture (default 640x480)\n"
    "  --mapper         the 3D picture's renderer (default hwrc)\n"
    "  --workspace F    the measurements' workspace (default: the study's own, as `view` keeps\n"
    "                   it, when there is one); a broken one, one of another study (its UIDs,\n"
    "                   geometry or voxel content differ) or one without a study identity\n"
    "                   (an older cardio4d's) is refused (exit 2)\n";

std::string fixed(double v, int decimals) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(decimals) << v;
  return s.str();
}

std::string utcNow() {
  const std::time_t now = std::time(nullptr);
  char text[64];
  std::strftime(text, sizeof text, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  return text;
}

std::string fileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A folder for the pictures before they are embedded, removed with them.
struct ScratchDir {
  fs::path path = fs::temp_directory_path() / ("cardio4d-report-" + std::to_string(::getpid()));
  ScratchDir() { fs::create_directories(path); }
  ~ScratchDir() {
    std::error_code ignored;
    fs::remove_all(path, ignored);
  }
};

Vec3 parseSeed(const std::string& text) {
  Vec3 p{};
  char c1 = 0, c2 = 0;
  std::istringstream in(text);
  if (!(in >> p[0] >> c1 >> p[1] >> c2 >> p[2]) || c1 != ',' || c2 != ',' || !(in >> std::ws).eof())
    throw UsageError("--seed expects x,y,z in mm, got '" + text + "'");
  return p;
}

// The patient and study fields of the DICOM header (the first image of the study read).
void addDicomFields(const std::string& input, StudyReport::Rows& rows) {
  const DicomScan scan = DicomFolderScan::scan(input);
  for (const DicomSlice& s : scan.slices) {
    if (!s.hasPixelData) continue;
    for (const auto& [name, value] : StudyReport::Rows{
             {"patient", s.patientName},
             {"patient ID", s.patientId},
             {"study ID", s.studyId},
             {"study date", s.studyDate + (s.studyTime.empty() ? "" : " " + s.studyTime)},
             {"study", s.studyDescription},
             {"accession", s.accession},
             {"study UID", s.studyUid}})
      if (!value.empty() && value != " ") rows.emplace_back(name, value);
    return;
  }
}

StudyReport::Rows studyRows(const std::string& input, const PhaseSeries& series) {
  StudyReport::Rows rows{{"input", input}};
  if (isDicomInput(input)) addDicomFields(input, rows);
  const VolumeGeometry& g = series.geometry();
  rows.emplace_back("grid", std::to_string(g.dimensions[0]) + " x " +
                                std::to_string(g.dimensions[1]) + " x " +
                                std::to_string(g.dimensions[2]) + " voxels");
  rows.emplace_back("spacing", fixed(g.spacing[0], 3) + " x " + fixed(g.spacing[1], 3) + " x " +
                                   fixed(g.spacing[2], 3) + " mm");
  rows.emplace_back("phases", std::to_string(series.size()) + " over R-R " +
                                  fixed(series.rrIntervalMs(), 0) + " ms (" +
                                  fixed(60000.0 / series.rrIntervalMs(), 0) + " bpm)");
  return rows;
}

void addFunction(const ChamberFunction& f, const std::string& chamber, bool automatic,
                 StudyReport& report) {
  const std::string label = chamber == "lv" ? "LV" : "RV";
  report.function = {
      {"chamber", label},
      {"EDV", fixed(f.edvMl, 1) + " ml (phase " + std::to_string(f.phaseEd) + ", " +
                  fixed(f.phasePercent[f.phaseEd], 0) + " %)"},
      {"ESV", fixed(f.esvMl, 1) + " ml (phase " + std::to_string(f.phaseEs) + ", " +
                  fixed(f.phasePercent[f.phaseEs], 0) + " %)"},
      {"SV", fixed(f.svMl, 1) + " ml"},
      {"EF", fixed(100 * f.ef, 1) + " %"},
      {"EF of the periodic fit",
       f.fitHarmonics > 0 ? fixed(100 * f.efFit, 1) + " %" : "(too few phases)"},
      {"threshold", fixed(f.thresholdHu, 0) + " HU (blood " + fixed(f.bloodHu, 0) +
                        ", myocardium " + fixed(f.myocardiumHu, 0) + ")"},
      {"seed", "(" + fixed(f.seedMm[0], 1) + ", " + fixed(f.seedMm[1], 1) + ", " +
                   fixed(f.seedMm[2], 1) + ") mm" + (automatic ? ", automatic" : ", given")}};
  report.phaseHeader = {"phase"};
  std::vector<std::string> percent{"R-R (%)"}, volume{label + " (ml)"};
  for (std::size_t k = 0; k < f.volumesMl.size(); ++k) {
    report.phaseHeader.push_back(std::to_string(k));
    percent.push_back(fixed(f.phasePercent[k], 0));
    volume.push_back(fixed(f.volumesMl[k], 1));
  }
  report.phaseRows = {percent, volume};
}

// The workspace whose measurements the report lists, and where it came from.
struct ReportWorkspace {
  std::optional<Workspace> content;  // nullopt: none
  std::string source;                // "workspace F", or why there is none
  fs::path file;
};

// --workspace F, else the study's default one when it exists (said on stderr). Throws
// WorkspaceError naming the file and the field when the one chosen does not load.
ReportWorkspace reportWorkspace(const std::string& input, const std::optional<std::string>& given) {
  const std::string study = studyName(input);
  fs::path file;
  if (given) {
    file = *given;
  } else {
    try {
      file = WorkspaceFile::defaultPath(study);
    } catch (const WorkspaceError& e) {
      std::cerr << "report: no workspace (" << e.what() << ")\n";
      return {std::nullopt, "no workspace: " + std::string(e.what()), {}};
    }
    if (!fs::exists(file)) {
      std::cerr << "report: no workspace: none given, the study's " << file.string()
                << " does not exist\n";
      return {std::nullopt, "no workspace: none given and the study has none", {}};
    }
  }
  ReportWorkspace w{WorkspaceFile::load(file), "workspace " + file.string(), file};
  std::cerr << "report: measurements from " << (given ? "" : "the study's default ") << w.source
            << "\n";
  return w;
}

// Refuses (std::invalid_argument, exit 2) a workspace that is not the study's: its measurements
// would be shown at the same world coordinates on another patient's images.
void checkBelongs(const ReportWorkspace& w, const PhaseSeries& series, const std::string& input) {
  if (!w.content) return;
  const std::string why = w.content->mismatch(StudyIdentity::of(series));
  if (!why.empty())
    throw std::invalid_argument("workspace " + w.file.string() + " is not the workspace of " +
                                input + ": " + why + "; no report written");
}

int runReport(const std::vector<std::string>& args) {
  const ArgParser p(args, {"out", "chamber", "seed", "size", "mapper", "nan", "workspace"});
  if (p.helpRequested()) {
    std::cout << kUsage;
    return 0;
  }
  if (p.positionals().size() != 1) throw UsageError(std::string("need one INPUT\n") + kUsage);
  const auto out = p.value("out");
  if (!out) throw UsageError(std::string("--out F.html is required\n") + kUsage);
  if (fs::path(*out).extension() != ".html" && fs::path(*out).extension() != ".htm")
    throw UsageError("--out " + *out + ": the report is HTML, give a .html name");
  const std::string chamber = p.value("chamber", "lv");
  if (chamber != "lv" && chamber != "rv")
    throw UsageError("--chamber must be lv or rv, got '" + chamber + "'");
  std::optional<Vec3> seed;
  if (const auto s = p.value("seed")) seed = parseSeed(*s);
  const Size size = parseSize(p.value("size", "640x480"), 16, 4096);
  SceneMapper mapper;
  try {
    mapper = parseSceneMapper(p.value("mapper", "hwrc"));
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  const std::string input = p.positionals()[0];
  const ReportWorkspace workspace = reportWorkspace(input, p.value("workspace"));
  if (!haveXDisplay())
    throw std::runtime_error("no display: run under xvfb-run (the 3D picture and plot need X)");

  auto series = std::make_shared<const PhaseSeries>(loadSeries(input, nanOption(p)));
  checkBelongs(workspace, *series, input);
  StudyReport report;
  report.generated = "generated by cardio4d on " + utcNow();
  report.study = studyRows(input, *series);
  if (workspace.content)
    addMeasurements(*workspace.content, *series, workspace.source, report);
  else
    report.measurementNote = workspace.source;
  const ScratchDir scratch;
  std::size_t shownPhase = 0;
  try {
    const bool automatic = !seed;
    if (automatic) seed = findChamberSeed(*series, chamber, input);
    const ChamberFunction f = VentricularFunction::measure(*series, *seed, BloodPoolOptions());
    addFunction(f, chamber, automatic, report);
    const std::string plot = (scratch.path / "curve.png").string();
    writeFunctionPlot(f, chamber == "lv" ? "LV" : "RV", plot);
    report.curvePng = fileBytes(plot);
    shownPhase = f.phaseEd;
  } catch (const std::invalid_argument& e) {
    report.functionNote = std::string("not measured: ") + e.what();
  }

  CardiacScene scene(series);
  scene.setCropToHeart(true);
  scene.setShading(true);
  scene.setMapper(mapper);
  scene.showPhase(shownPhase);
  SceneSnapshot snapshot(scene, size.width, size.height);
  const std::string view = (scratch.path / "view.png").string();
  writeImage(snapshot.render(), view);
  if (!snapshot.notice().empty()) std::cerr << "report: " << snapshot.notice() << "\n";
  report.viewPng = fileBytes(view);
  report.viewCaption = "phase " + std::to_string(shownPhase) + " (" +
                       fixed(series->phase(shownPhase).rrPercent, 0) + " % R-R" +
                       (report.function.empty() ? "" : ", end-diastole") + "), " +
                       sceneMapperName(scene.mapper()) + ", LAO 30 caudal 20";
  report.write(*out);
  std::cout << "report: " << *out << (report.function.empty() ? " (no function: see the note)" : "")
            << "\n";
  return 0;
}

}  // namespace

CARDIO4D_COMMAND("report", "one-page HTML study report: identifiers, 3D view, EF, volume curve",
                 runReport);

}  // namespace cardio
