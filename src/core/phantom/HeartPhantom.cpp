#include "core/phantom/HeartPhantom.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "core/KeyValueList.h"
#include "core/ParallelFor.h"
#include "core/phantom/PhantomVoxeliser.h"

namespace cardio {

namespace {

constexpr double kFieldOfViewMm = 200.0;
constexpr double kMaxBytes = 8.0 * 1024 * 1024 * 1024;

std::vector<double> splitNumbers(const std::string& text, const std::string& key) {
  std::vector<double> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find('x', start), text.size());
    const std::string part = text.substr(start, end - start);
    try {
      std::size_t used = 0;
      const double d = std::stod(part, &used);
      if (used != part.size() || !std::isfinite(d)) throw std::invalid_argument(part);
      out.push_back(d);
    } catch (const std::exception&) {
      throw std::invalid_argument("phantom: " + key + " expects numbers separated by 'x', got '" +
                                  text + "'");
    }
    start = end + 1;
  }
  return out;
}

std::array<int, 3> parseDimensions(const KeyValueList& kv) {
  if (kv.has("size") && kv.has("dims"))
    throw std::invalid_argument("phantom: give size or dims, not both");
  std::array<int, 3> dims{192, 192, 192};
  if (kv.has("size")) {
    const int n = kv.integer("size", 192);
    dims = {n, n, n};
  } else if (kv.has("dims")) {
    const auto v = splitNumbers(kv.text("dims", ""), "dims");
    if (v.size() != 3) throw std::invalid_argument("phantom: dims expects XxYxZ");
    for (int a = 0; a < 3; ++a) {
      if (v[a] != std::floor(v[a]) || std::abs(v[a]) > 1e6)
        throw std::invalid_argument("phantom: dims expects integers");
      dims[a] = static_cast<int>(v[a]);
    }
  }
  const std::string key = kv.has("dims") ? "dims" : "size";
  for (int n : dims)
    if (n < 16 || n > 2048)
      throw std::invalid_argument("phantom: " + key + " must be 16..2048 voxels per axis, got " +
                                  std::to_string(n));
  return dims;
}

Vec3 parseSpacing(const KeyValueList& kv, const std::array<int, 3>& dims) {
  Vec3 spacing{kFieldOfViewMm / dims[0], kFieldOfViewMm / dims[1], kFieldOfViewMm / dims[2]};
  if (!kv.has("spacing")) return spacing;
  auto v = splitNumbers(kv.text("spacing", ""), "spacing");
  if (v.size() == 1) v = {v[0], v[0], v[0]};
  if (v.size() != 3) throw std::invalid_argument("phantom: spacing expects AxBxC or A (mm)");
  for (int a = 0; a < 3; ++a) {
    if (!(v[a] > 0 && v[a] <= 20))
      throw std::invalid_argument("phantom: spacing must be in (0, 20] mm, got '" +
                                  kv.text("spacing", "") + "'");
    spacing[a] = v[a];
  }
  return spacing;
}

// Counter-based noise: a hash of (seed, phase, voxel), independent of which thread runs it.
std::uint64_t splitmix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// Marsaglia's polar method: two independent standard normal deviates from one key (the
// rejection loop draws its points from the key and the attempt number, so it stays
// deterministic).
std::pair<double, double> gaussianPair(std::uint64_t key) {
  for (std::uint64_t attempt = 0;; ++attempt) {
    const std::uint64_t r = splitmix64(key + attempt * 0x632be59bd9b4e019ULL);
    const double u = static_cast<double>(r >> 32) * 0x1.0p-31 - 1.0;
    const double v = static_cast<double>(r & 0xffffffffULL) * 0x1.0p-31 - 1.0;
    const double s = u * u + v * v;
    if (s > 0 && s < 1) {
      const double f = std::sqrt(-2 * std::log(s) / s);
      return {u * f, v * f};
    }
  }
}

}  // namespace

PhantomOptions PhantomOptions::parse(const std::string& keyValues) {
  std::string text = keyValues;
  if (text.rfind("phantom:", 0) == 0) text = text.substr(8);
  const KeyValueList kv(
      text, {"size", "dims", "spacing", "phases", "hr", "ef", "noise", "seed", "lvot"}, "phantom");
  PhantomOptions o;
  o.dimensions = parseDimensions(kv);
  o.spacing = parseSpacing(kv, o.dimensions);
  o.phases = kv.integer("phases", o.phases);
  if (o.phases < 1 || o.phases > 200)
    throw std::invalid_argument("phantom: phases must be 1..200, got " + std::to_string(o.phases));
  o.heartRateBpm = kv.number("hr", o.heartRateBpm);
  if (o.heartRateBpm < 20 || o.heartRateBpm > 250)
    throw std::invalid_argument("phantom: hr must be 20..250 bpm, got " + kv.text("hr", ""));
  o.ejectionFraction = kv.number("ef", o.ejectionFraction);
  if (o.ejectionFraction > 1) o.ejectionFraction /= 100;  // given in percent
  if (!(o.ejectionFraction > 0.2 && o.ejectionFraction < 0.85))
    throw std::invalid_argument("phantom: ef must be in (0.2, 0.85) or (20, 85) %, got " +
                                kv.text("ef", ""));
  o.noiseSigmaHu = kv.number("noise", o.noiseSigmaHu);
  if (!(o.noiseSigmaHu >= 0 && o.noiseSigmaHu <= 1000))
    throw std::invalid_argument("phantom: noise must be 0..1000 HU, got " + kv.text("noise", ""));
  const double seed = kv.number("seed", o.seed);
  if (seed < 0 || seed > 4294967295.0 || seed != std::floor(seed))
    throw std::invalid_argument("phantom: seed must be an integer 0..4294967295, got " +
                                kv.text("seed", ""));
  o.seed = static_cast<std::uint32_t>(seed);
  const std::string lvot = kv.text("lvot", "closed");
  if (lvot != "open" && lvot != "closed")
    throw std::invalid_argument("phantom: lvot must be open or closed, got '" + lvot + "'");
  o.aorticValveOpen = lvot == "open";
  // int16 phases plus the float thorax voxelised once (HeartPhantom::generate).
  const double voxels = 1.0 * o.dimensions[0] * o.dimensions[1] * o.dimensions[2];
  const double bytes = voxels * (2.0 * o.phases + 4.0);
  if (bytes > kMaxBytes)
    throw std::invalid_argument("phantom: " + std::string(kv.has("dims") ? "dims" : "size") +
                                " x phases needs " + std::to_string(bytes / (1 << 30)) +
                                " GiB, more than 8 GiB");
  return o;
}

std::string PhantomTruth::toJson() const {
  nlohmann::json j;
  j["phases"] = phasePercent.size();
  j["phase_percent"] = phasePercent;
  j["rr_interval_ms"] = rrIntervalMs;
  j["heart_rate_bpm"] = heartRateBpm;
  j["ejection_fraction"] = ejectionFraction;
  j["chamber_volume_ml"] = chamberMl;
  j["dimensions"] = dimensions;
  j["spacing_mm"] = spacing;
  j["origin_mm"] = origin;
  j["noise_sigma_hu"] = noiseSigmaHu;
  j["seed"] = seed;
  return j.dump(2);
}

HeartPhantom::HeartPhantom(const PhantomOptions& options) : options_(options) {}

VolumeGeometry HeartPhantom::geometry() const {
  VolumeGeometry g;
  g.dimensions = options_.dimensions;
  g.spacing = options_.spacing;
  for (int a = 0; a < 3; ++a) g.origin[a] = -0.5 * (g.dimensions[a] - 1) * g.spacing[a];
  return g;
}

double HeartPhantom::phasePercent(int phase) const { return 100.0 * phase / options_.phases; }

PhantomAnatomy HeartPhantom::anatomy(int phase) const {
  return PhantomAnatomy(phasePercent(phase) / 100, options_.ejectionFraction,
                        options_.aorticValveOpen);
}

PhaseSeries HeartPhantom::generate() const {
  const VolumeGeometry g = geometry();
  g.validate("phantom");
  const auto& d = g.dimensions;
  const std::size_t sliceSize = static_cast<std::size_t>(d[0]) * d[1];
  const int phases = options_.phases, slices = d[2];

  // The thorax does not move: voxelise it once and reuse it wherever the heart does not reach.
  const PhantomAnatomy still = anatomy(0);
  const std::vector<PhantomSolid> thorax(still.solids().begin(),
                                         still.solids().begin() + still.staticCount());
  std::vector<float> background(g.voxelCount());
  parallelFor(slices, [&](long k) {
    PhantomVoxeliser(thorax, g).slice(static_cast<int>(k), background.data() + k * sliceSize);
  });

  std::vector<PhantomAnatomy> anatomies;
  std::vector<Volume> volumes;
  for (int k = 0; k < phases; ++k) {
    anatomies.push_back(anatomy(k));
    volumes.emplace_back(g, 0);
  }
  const double sigma = options_.noiseSigmaHu;
  parallelFor(static_cast<long>(phases) * slices, [&](long t) {
    const int phase = static_cast<int>(t / slices), k = static_cast<int>(t % slices);
    std::vector<float> values(sliceSize);
    PhantomVoxeliser(anatomies[phase].solids(), g, still.staticCount(), background.data())
        .slice(k, values.data());
    const std::uint64_t key =
        splitmix64((std::uint64_t{options_.seed} << 32) ^ static_cast<std::uint64_t>(phase));
    int16_t* out = volumes[phase].data() + k * sliceSize;
    std::pair<double, double> noise{0, 0};
    for (int j = 0; j < d[1]; ++j) {
      // Voxels (2n, 2n + 1) of a row share one hash of their pair's index.
      const std::uint64_t pairs = (static_cast<std::uint64_t>(k) * d[1] + j) * ((d[0] + 1) / 2);
      for (int i = 0; i < d[0]; ++i) {
        if (sigma > 0 && i % 2 == 0) noise = gaussianPair(key ^ splitmix64(pairs + i / 2));
        const double hu = values[static_cast<std::size_t>(j) * d[0] + i] +
                          sigma * (i % 2 == 0 ? noise.first : noise.second);
        out[static_cast<std::size_t>(j) * d[0] + i] =
            static_cast<int16_t>(std::lround(std::clamp(hu, -32768.0, 32767.0)));
      }
    }
  });

  PhaseSeries series(truth().rrIntervalMs);
  for (int k = 0; k < phases; ++k)
    series.add(std::move(volumes[k]), phasePercent(k), "phantom phase " + std::to_string(k));
  return series;
}

PhantomTruth HeartPhantom::truth() const {
  PhantomTruth t;
  for (int k = 0; k < options_.phases; ++k) {
    t.phasePercent.push_back(phasePercent(k));
    const PhantomAnatomy a = anatomy(k);
    for (const auto& c : a.chambers()) t.chamberMl[c.name].push_back(c.volumeMl);
  }
  const double edv = PhantomAnatomy(0, options_.ejectionFraction).chamber("LV").volumeMl;
  const double esv =
      PhantomAnatomy(PhantomMotion::kEndSystole, options_.ejectionFraction).chamber("LV").volumeMl;
  t.ejectionFraction = (edv - esv) / edv;
  t.rrIntervalMs = 60000.0 / options_.heartRateBpm;
  t.heartRateBpm = options_.heartRateBpm;
  const VolumeGeometry g = geometry();
  t.dimensions = g.dimensions;
  t.spacing = g.spacing;
  t.origin = g.origin;
  t.noiseSigmaHu = options_.noiseSigmaHu;
  t.seed = options_.seed;
  return t;
}

}  // namespace cardio
