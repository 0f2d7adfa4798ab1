#include "bench/MatchedError.h"

#include <algorithm>
#include <cmath>

namespace cardio {

namespace {

std::vector<BenchmarkRecord> recordsOf(const std::vector<BenchmarkRecord>& records,
                                       const std::string& dataset, const std::string& mapper) {
  std::vector<BenchmarkRecord> out;
  for (const auto& r : records)
    if (r.dataset == dataset && r.mapper == mapper && r.ms > 0) out.push_back(r);
  return out;
}

double logOf(double v) { return std::log(std::max(v, 1e-9)); }

}  // namespace

std::optional<ErrorBracket> bracketError(const std::vector<BenchmarkRecord>& records,
                                         const std::string& dataset, const std::string& mapper,
                                         double bound) {
  std::optional<ErrorBracket> bracket;
  for (const auto& r : recordsOf(records, dataset, mapper))
    if (r.rmse <= bound && (!bracket || r.step > bracket->within.step)) bracket = {r, {}};
  if (!bracket) return bracket;
  for (const auto& r : recordsOf(records, dataset, mapper))
    if (r.step > bracket->within.step && (!bracket->outside || r.step < bracket->outside->step))
      bracket->outside = r;
  return bracket;
}

std::optional<MatchedPoint> pointAtError(const std::vector<BenchmarkRecord>& records,
                                         const std::string& dataset, const std::string& mapper,
                                         double bound) {
  const auto bracket = bracketError(records, dataset, mapper, bound);
  if (!bracket) return std::nullopt;
  const BenchmarkRecord& in = bracket->within;
  MatchedPoint p;
  p.maxErr = in.maxErr;
  if (!bracket->outside) {
    p.rmse = in.rmse;
    p.fps = in.fps();
    p.step = in.step;
    return p;
  }
  const BenchmarkRecord& out = *bracket->outside;
  // RMSE falls as a power of the step, fps as another: both lines are straight in log-log.
  const double t = (logOf(bound) - logOf(out.rmse)) / (logOf(in.rmse) - logOf(out.rmse));
  auto lerpLog = [t](double a, double b) { return std::exp(logOf(a) + t * (logOf(b) - logOf(a))); };
  p.rmse = bound;
  p.fps = lerpLog(out.fps(), in.fps());
  p.step = lerpLog(out.step, in.step);
  p.bracketed = true;
  return p;
}

std::optional<double> errorFloor(const std::vector<BenchmarkRecord>& records,
                                 const std::string& dataset, const std::string& mapper) {
  std::optional<double> floor;
  for (const auto& r : recordsOf(records, dataset, mapper))
    if (!floor || r.rmse < *floor) floor = r.rmse;
  return floor;
}

std::optional<double> comparisonError(const std::vector<BenchmarkRecord>& records,
                                      const std::string& dataset, const std::string& a,
                                      const std::string& b, double bound) {
  const auto fa = errorFloor(records, dataset, a), fb = errorFloor(records, dataset, b);
  if (!fa || !fb) return std::nullopt;
  const double worst = std::max(*fa, *fb);
  return worst <= bound ? bound : worst * (1.0 + kFloorMargin);
}

std::optional<MatchedRatio> matchedRatio(const std::vector<BenchmarkRecord>& records,
                                         const std::string& dataset, const std::string& a,
                                         const std::string& b, double bound) {
  const auto error = comparisonError(records, dataset, a, b, bound);
  if (!error) return std::nullopt;
  const auto pa = pointAtError(records, dataset, a, *error);
  const auto pb = pointAtError(records, dataset, b, *error);
  if (!pa || !pb) return std::nullopt;
  MatchedRatio m;
  m.a = a;
  m.b = b;
  m.bound = bound;
  m.rmse = *error;
  for (const auto& name : {a, b})
    if (*errorFloor(records, dataset, name) > bound) m.notReaching.push_back(name);
  m.pointA = *pa;
  m.pointB = *pb;
  m.ratio = pa->fps / pb->fps;
  return m;
}

}  // namespace cardio
