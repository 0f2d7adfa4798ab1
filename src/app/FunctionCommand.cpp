// `cardio4d function INPUT [--chamber lv|rv] [--seed x,y,z] [--json] [--plot F.png]`: the
// chamber's blood-pool volume in every phase, ED/ES, EDV, ESV, SV and EF (sampled and from the
// periodic fit), as docs/FUNCTION.md describes.
#include <chrono>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "ArgParser.h"
#include "Command.h"
#include "NanOption.h"
#include "ChamberAnalysis.h"
#include "io/volume/SeriesLoader.h"

namespace cardio {
namespace {

const char* const kUsage =
    "usage: cardio4d function INPUT [--chamber lv|rv] [--seed x,y,z] [--papillary in|out]\n"
    "                         [--json] [--plot F.png] [--nan replace|refuse]\n\n"
    "Segments the chamber's contrast-filled blood pool in every phase and reports its volume\n"
    "curve, end-diastole and end-systole, EDV, ESV, SV and EF (sampled, and from a periodic\n"
    "fit through the phase volumes).\n"
    "  --chamber lv|rv     the ventricle (default lv)\n"
    "  --seed x,y,z        a point in the chamber, mm (patient LPS); default: found in the\n"
    "                      image (the largest blood pool for the LV, the most anterior one\n"
    "                      right of it for the RV)\n"
    "  --papillary in|out  papillary muscles and trabeculae in the blood pool (default in)\n"
    "  --json              print one JSON object\n"
    "  --plot F.png        write the volume curve over R-R with ED and ES marked (needs X)\n";

Vec3 parseSeed(const std::string& text) {
  Vec3 p{};
  std::istringstream in(text);
  char comma1 = 0, comma2 = 0;
  if (!(in >> p[0] >> comma1 >> p[1] >> comma2 >> p[2]) || comma1 != ',' || comma2 != ',' ||
      !(in >> std::ws).eof())
    throw UsageError("--seed expects x,y,z in mm, got '" + text + "'");
  return p;
}

int runFunction(const std::vector<std::string>& argv) {
  const ArgParser args(argv, {"chamber", "seed", "papillary", "plot", "nan"}, {"json"});
  if (args.helpRequested()) {
    std::cout << kUsage;
    return 0;
  }
  if (args.positionals().size() != 1)
    throw UsageError(std::string("function takes one INPUT\n") + kUsage);
  const std::string input = args.positionals().front();
  const std::string chamber = args.value("chamber", "lv");
  if (chamber != "lv" && chamber != "rv")
    throw UsageError("--chamber must be lv or rv, got '" + chamber + "'");
  const std::string papillary = args.value("papillary", "in");
  if (papillary != "in" && papillary != "out")
    throw UsageError("--papillary must be in or out, got '" + papillary + "'");
  std::optional<Vec3> seed;
  if (const auto s = args.value("seed")) seed = parseSeed(*s);

  const PhaseSeries series = loadSeries(input, nanOption(args));
  const bool automatic = !seed;
  if (automatic) seed = findChamberSeed(series, chamber, input);
  BloodPoolOptions options;
  options.papillaryInPool = papillary == "in";
  const auto start = std::chrono::steady_clock::now();
  const ChamberFunction f = VentricularFunction::measure(series, *seed, options);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (const auto plot = args.value("plot"))
    writeFunctionPlot(f, chamber == "lv" ? "LV" : "RV", *plot);

  if (args.has("json")) {
    const nlohmann::json j = {{"input", input},
                              {"chamber", chamber},
                              {"phase_percent", f.phasePercent},
                              {"volumes_ml", f.volumesMl},
                              {"phase_ed", f.phaseEd},
                              {"phase_es", f.phaseEs},
                              {"edv_ml", f.edvMl},
                              {"esv_ml", f.esvMl},
                              {"sv_ml", f.svMl},
                              {"ef", f.ef},
                              {"ef_fit", f.efFit},
                              {"fit_harmonics", f.fitHarmonics},
                              {"threshold_hu", f.thresholdHu},
                              {"blood_hu", f.bloodHu},
                              {"myocardium_hu", f.myocardiumHu},
                              {"seed_mm", f.seedMm},
                              {"seed", automatic ? "automatic" : "given"},
                              {"papillary", papillary},
                              {"cut_off_ml", f.cutOffMl},
                              {"seconds_per_phase", seconds / f.volumesMl.size()}};
    std::cout << j.dump() << "\n";
    return 0;
  }
  std::ostringstream s;
  s.precision(4);
  s << chamber << " of " << input << ": " << f.volumesMl.size() << " phases, seed (" << f.seedMm[0]
    << ", " << f.seedMm[1] << ", " << f.seedMm[2] << ") mm" << (automatic ? " (automatic)" : "")
    << ", threshold " << f.thresholdHu << " HU (blood " << f.bloodHu << ", myocardium "
    << f.myocardiumHu << ")\n  volumes (ml):";
  for (double v : f.volumesMl) s << " " << v;
  s << "\n  ED phase " << f.phaseEd << " (" << f.phasePercent[f.phaseEd] << " %), ES phase "
    << f.phaseEs << " (" << f.phasePercent[f.phaseEs] << " %)\n  EDV " << f.edvMl << " ml, ESV "
    << f.esvMl << " ml, SV " << f.svMl << " ml, EF " << 100 * f.ef << " % (fit " << 100 * f.efFit
    << " %)\n";
  std::cout << s.str();
  return 0;
}

}  // namespace

CARDIO4D_COMMAND("function", "chamber volumes over the cycle: EDV, ESV, SV, EF", runFunction);

}  // namespace cardio
