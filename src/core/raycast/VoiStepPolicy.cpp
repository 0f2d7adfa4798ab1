#include "core/raycast/VoiStepPolicy.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace cardio {

MultiresAdjust parseMultiresAdjust(const std::string& name) {
  if (name == "exact") return MultiresAdjust::Exact;
  if (name == "lambda") return MultiresAdjust::Lambda;
  if (name == "none") return MultiresAdjust::None;
  throw std::invalid_argument("unknown multiresolution adjustment '" + name +
                              "' (known: exact, lambda, none)");
}

std::string multiresAdjustName(MultiresAdjust adjust) {
  switch (adjust) {
    case MultiresAdjust::Lambda:
      return "lambda";
    case MultiresAdjust::None:
      return "none";
    default:
      return "exact";
  }
}

VoiStepPolicy::VoiStepPolicy(const Vec3& low, const Vec3& high, int n, MultiresAdjust adjust,
                             double lambda)
    : low_(low), high_(high), n_(n), adjust_(adjust), lambda_(lambda) {
  for (int a = 0; a < 3; ++a)
    if (!std::isfinite(low[a]) || !std::isfinite(high[a]) || low[a] > high[a])
      throw std::invalid_argument("multiresolution: the VOI needs finite corners with low <= high");
  if (n < 2)
    throw std::invalid_argument("multiresolution: the large step must be n >= 2 small steps, not " +
                                std::to_string(n));
  if (!(lambda > 0) || !std::isfinite(lambda))
    throw std::invalid_argument("multiresolution: lambda must be a positive number");
  largeFactor_ = adjust == MultiresAdjust::Exact    ? 1.0
                 : adjust == MultiresAdjust::Lambda ? lambda / n
                                                    : 1.0 / n;
}

std::pair<Vec3, Vec3> VoiStepPolicy::centredBox(const VolumeGeometry& geometry, double fraction) {
  if (!(fraction > 0 && fraction <= 1))
    throw std::invalid_argument("multiresolution: a VOI fraction must be in (0, 1]");
  Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  const auto& d = geometry.dimensions;
  for (int corner = 0; corner < 8; ++corner) {
    const Vec3 ijk{corner & 1 ? d[0] - 1.0 : 0.0, corner & 2 ? d[1] - 1.0 : 0.0,
                   corner & 4 ? d[2] - 1.0 : 0.0};
    const Vec3 w = geometry.voxelToWorld(ijk);
    for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], w[a]), hi[a] = std::max(hi[a], w[a]);
  }
  const double scale = std::cbrt(fraction);
  Vec3 low, high;
  for (int a = 0; a < 3; ++a) {
    const double centre = 0.5 * (lo[a] + hi[a]), half = 0.5 * scale * (hi[a] - lo[a]);
    low[a] = centre - half;
    high[a] = centre + half;
  }
  return {low, high};
}

std::pair<Vec3, Vec3> VoiStepPolicy::parseVoi(const std::string& text,
                                              const VolumeGeometry& geometry) {
  std::vector<double> values;
  std::stringstream in(text);
  std::string item;
  const std::string expected =
      "' (expected x0,y0,z0,x1,y1,z1 in mm or a fraction of the volume in (0, 1])";
  while (std::getline(in, item, ',')) {
    std::size_t used = 0;
    try {
      values.push_back(std::stod(item, &used));
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != item.size() || !std::isfinite(values.back()))
      throw std::invalid_argument("bad VOI '" + text + expected);
  }
  if (values.size() == 1) {
    if (!(values[0] > 0 && values[0] <= 1))
      throw std::invalid_argument("bad VOI '" + text + expected);
    return centredBox(geometry, values[0]);
  }
  if (values.size() != 6 || text.back() == ',')
    throw std::invalid_argument("bad VOI '" + text + expected);
  Vec3 low, high;
  for (int a = 0; a < 3; ++a) {
    low[a] = std::min(values[a], values[a + 3]);
    high[a] = std::max(values[a], values[a + 3]);
  }
  return {low, high};
}

RayInterval VoiStepPolicy::span(const Vec3& origin, const Vec3& direction) const {
  const RayInterval r = intersectBox(origin, direction, low_, high_);
  if (r.empty())
    return {std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  return r;
}

std::string VoiStepPolicy::describe() const {
  std::ostringstream s;
  s << "VOI (" << low_[0] << "," << low_[1] << "," << low_[2] << ")-(" << high_[0] << ","
    << high_[1] << "," << high_[2] << ") mm, n = " << n_ << ", " << multiresAdjustName(adjust_);
  if (adjust_ == MultiresAdjust::Lambda) s << " " << lambda_;
  return s.str();
}

}  // namespace cardio
