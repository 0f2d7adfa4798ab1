#include "core/analysis/BloodThreshold.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace cardio {

namespace {

constexpr double kLowHu = -1024, kBinHu = 4;
constexpr int kBins = 1024;       // -1024 .. 3072 HU
constexpr double kSmoothHu = 12;  // Gaussian smoothing of the histogram (sigma)

// Bin b is centred on kLowHu + b kBinHu, so integer HU values sit on bin centres.
int binOf(double hu) {
  return std::clamp(static_cast<int>(std::lround((hu - kLowHu) / kBinHu)), 0, kBins - 1);
}
double huOf(double bin) { return kLowHu + bin * kBinHu; }

std::vector<double> smooth(const std::vector<double>& h) {
  const int r = static_cast<int>(3 * kSmoothHu / kBinHu);
  std::vector<double> w(2 * r + 1);
  for (int i = -r; i <= r; ++i) w[i + r] = std::exp(-0.5 * std::pow(i * kBinHu / kSmoothHu, 2));
  std::vector<double> out(h.size(), 0.0);
  for (int b = 0; b < kBins; ++b)
    for (int i = -r; i <= r; ++i)
      if (b + i >= 0 && b + i < kBins) out[b] += w[i + r] * h[b + i];
  return out;
}

// Local maxima positions (in bins, refined by a parabola through the three top bins).
std::vector<double> peaks(const std::vector<double>& h) {
  std::vector<double> out;
  for (int b = 1; b + 1 < kBins; ++b)
    if (h[b] > 0 && h[b] >= h[b - 1] && h[b] > h[b + 1]) {
      const double den = h[b - 1] - 2 * h[b] + h[b + 1];
      out.push_back(b + (den < 0 ? 0.5 * (h[b - 1] - h[b + 1]) / den : 0.0));
    }
  return out;
}

double heightAt(const std::vector<double>& h, double bin) {
  return h[std::clamp(static_cast<int>(std::lround(bin)), 0, kBins - 1)];
}

std::string mm(const Vec3& p) {
  std::ostringstream s;
  s << "(" << p[0] << ", " << p[1] << ", " << p[2] << ") mm";
  return s.str();
}

}  // namespace

BloodThreshold::BloodThreshold(double bloodHu, double myocardiumHu)
    : bloodHu_(bloodHu), myocardiumHu_(myocardiumHu) {
  if (!(bloodHu - myocardiumHu >= kMinContrastHu))
    throw std::invalid_argument("blood pool: blood must be at least 100 HU above myocardium");
}

double BloodThreshold::bloodFraction(double hu) const {
  return std::clamp((hu - myocardiumHu_) / (bloodHu_ - myocardiumHu_), 0.0, 1.0);
}

BloodThreshold BloodThreshold::fromNeighbourhood(const Volume& volume, const Vec3& seedMm,
                                                 double radiusMm) {
  const VolumeGeometry& g = volume.geometry();
  const Vec3 c = g.worldToVoxel(seedMm);
  const auto& d = g.dimensions;
  for (int a = 0; a < 3; ++a)
    if (!(c[a] > -0.5 && c[a] < d[a] - 0.5))
      throw std::invalid_argument("blood pool: seed " + mm(seedMm) + " is outside the volume");
  int lo[3], hi[3];
  for (int a = 0; a < 3; ++a) {
    const double r = radiusMm / g.spacing[a];
    lo[a] = std::max(0, static_cast<int>(std::floor(c[a] - r)));
    hi[a] = std::min(d[a] - 1, static_cast<int>(std::ceil(c[a] + r)));
  }
  std::vector<double> histogram(kBins, 0.0), nearSeed;
  const int si = static_cast<int>(std::lround(c[0])), sj = static_cast<int>(std::lround(c[1])),
            sk = static_cast<int>(std::lround(c[2]));
  for (int k = lo[2]; k <= hi[2]; ++k)
    for (int j = lo[1]; j <= hi[1]; ++j)
      for (int i = lo[0]; i <= hi[0]; ++i) {
        const double dx = (i - c[0]) * g.spacing[0], dy = (j - c[1]) * g.spacing[1],
                     dz = (k - c[2]) * g.spacing[2];
        if (dx * dx + dy * dy + dz * dz > radiusMm * radiusMm) continue;
        const int16_t hu = volume.at(i, j, k);
        histogram[binOf(hu)] += 1;
        if (std::abs(i - si) <= 1 && std::abs(j - sj) <= 1 && std::abs(k - sk) <= 1)
          nearSeed.push_back(hu);
      }
  std::nth_element(nearSeed.begin(), nearSeed.begin() + nearSeed.size() / 2, nearSeed.end());
  const double seedHu = nearSeed[nearSeed.size() / 2];
  if (seedHu < kMinBloodHu) {
    std::ostringstream s;
    s << "blood pool: the seed " << mm(seedMm) << " is not in a contrast-filled chamber (median "
      << seedHu << " HU, below " << kMinBloodHu << " HU)";
    throw std::invalid_argument(s.str());
  }
  const std::vector<double> h = smooth(histogram);
  const std::vector<double> found = peaks(h);
  double blood = -1, myocardium = -1;
  for (double p : found)
    if (blood < 0 || std::abs(huOf(p) - seedHu) < std::abs(huOf(blood) - seedHu)) blood = p;
  if (blood < 0 || huOf(blood) < kMinBloodHu)
    throw std::invalid_argument("blood pool: no blood-pool peak in the histogram around " +
                                mm(seedMm));
  for (double p : found)
    if (huOf(p) >= kSoftTissueHu && huOf(p) <= huOf(blood) - kMinContrastHu &&
        (myocardium < 0 || heightAt(h, p) > heightAt(h, myocardium)))
      myocardium = p;
  if (myocardium < 0) {
    std::ostringstream s;
    s << "blood pool: no myocardium peak between " << kSoftTissueHu << " and "
      << huOf(blood) - kMinContrastHu << " HU within " << radiusMm << " mm of " << mm(seedMm);
    throw std::invalid_argument(s.str());
  }
  return BloodThreshold(huOf(blood), huOf(myocardium));
}

}  // namespace cardio
