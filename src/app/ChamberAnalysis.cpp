#include "ChamberAnalysis.h"

#include <stdexcept>
#include <vector>

#include "bench/BenchmarkPlot.h"
#include "core/analysis/ChamberSeedFinder.h"
#include "core/analysis/PeriodicFit.h"

namespace cardio {

Vec3 findChamberSeed(const PhaseSeries& series, const std::string& chamber,
                     const std::string& input) {
  const std::optional<Vec3> seed = ChamberSeedFinder(series.phase(0).volume).seed(chamber);
  if (!seed)
    throw std::invalid_argument(
        "no " + chamber + " chamber found in " + input +
        ": no contrast-filled blood pool of at least 8 mm radius clear of the volume's edge" +
        (chamber == "rv" ? " right of and anterior to the LV" : "") + " (give --seed x,y,z)");
  return *seed;
}

void writeFunctionPlot(const ChamberFunction& f, const std::string& label,
                       const std::string& path) {
  std::vector<double> t;
  for (double p : f.phasePercent) t.push_back(p / 100);
  PlotSeries phases{"phase volumes", f.phasePercent, f.volumesMl};
  // ED and ES as vertical marks from zero up to their volumes (a line needs two points).
  const double edAt = f.phasePercent[f.phaseEd], esAt = f.phasePercent[f.phaseEs];
  PlotSeries ed{"ED", {edAt, edAt}, {0, f.edvMl}};
  PlotSeries es{"ES", {esAt, esAt}, {0, f.esvMl}};
  std::vector<PlotSeries> series{phases};
  if (f.fitHarmonics > 0) {
    const PeriodicFit fit(t, f.volumesMl);
    PlotSeries curve{"periodic fit", {}, {}};
    for (int k = 0; k <= 200; ++k) {
      curve.x.push_back(k / 2.0);
      curve.y.push_back(fit(k / 200.0));
    }
    series.push_back(curve);
  }
  series.push_back(ed);
  series.push_back(es);
  PlotSpec spec;
  spec.title = label + " volume over R-R";
  spec.xLabel = "R-R interval (%)";
  spec.yLabel = "volume (ml)";
  spec.logX = spec.logY = false;
  writeBenchmarkPlot(series, spec, path);
}

}  // namespace cardio
