#include "core/analysis/VentricularFunction.h"

#include <algorithm>
#include <stdexcept>

#include "core/ParallelFor.h"
#include "core/analysis/PeriodicFit.h"

namespace cardio {

ChamberFunction VentricularFunction::measure(const PhaseSeries& series, const Vec3& seedMm,
                                             const BloodPoolOptions& options,
                                             FunctionProgress* progress) {
  auto cancelled = [progress] { return progress && progress->cancel.load(); };
  auto done = [progress] {
    if (progress) ++progress->phasesDone;
  };
  if (series.empty()) throw std::invalid_argument("function: the series has no phases");
  const BloodThreshold threshold =
      BloodThreshold::fromNeighbourhood(series.phase(0).volume, seedMm);
  const BloodPoolSegmenter segmenter(threshold, options);
  const std::size_t n = series.size();
  std::vector<BloodPool> pools(n);
  pools[0] = segmenter.segment(series.phase(0).volume, seedMm);
  if (!pools[0].found)
    throw std::invalid_argument("function: no blood pool at the seed in phase 0");
  done();
  parallelFor(static_cast<long>(n) - 1, [&](long k) {
    if (cancelled()) return;
    pools[k + 1] = segmenter.segment(series.phase(k + 1).volume, pools[0].centreMm);
    done();
  });
  if (cancelled()) throw FunctionCancelled("function: cancelled");

  ChamberFunction f;
  f.seedMm = seedMm;
  f.bloodHu = threshold.bloodHu();
  f.myocardiumHu = threshold.myocardiumHu();
  f.thresholdHu = threshold.thresholdHu();
  for (std::size_t k = 0; k < n; ++k) {
    if (!pools[k].found)
      throw std::invalid_argument("function: the chamber is lost in phase " + std::to_string(k));
    f.phasePercent.push_back(series.phase(k).rrPercent);
    f.volumesMl.push_back(pools[k].volumeMl);
    f.cutOffMl.push_back(pools[k].cutOffMl);
    if (options.keepMask) f.masks.push_back(std::move(pools[k].mask));
  }
  const auto& v = f.volumesMl;
  f.phaseEd = static_cast<std::size_t>(std::max_element(v.begin(), v.end()) - v.begin());
  f.phaseEs = static_cast<std::size_t>(std::min_element(v.begin(), v.end()) - v.begin());
  f.edvMl = v[f.phaseEd];
  f.esvMl = v[f.phaseEs];
  f.svMl = f.edvMl - f.esvMl;
  f.ef = f.svMl / f.edvMl;
  f.efFit = f.ef;
  if (n >= 3) {
    std::vector<double> t;
    for (double p : f.phasePercent) t.push_back(p / 100);
    const PeriodicFit fit(t, v);
    f.fitHarmonics = fit.harmonics();
    f.efFit = (fit.maximum() - fit.minimum()) / fit.maximum();
  }
  return f;
}

}  // namespace cardio
