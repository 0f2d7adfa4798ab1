#include "io/dicom/DicomPhaseKey.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <cctype>

namespace cardio {
namespace {

std::optional<double> median(std::vector<double> v) {
  if (v.empty()) return std::nullopt;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

using Slices = std::vector<const DicomSlice*>;

std::optional<double> rrInterval(const Slices& slices) {
  std::vector<double> rr;
  for (const DicomSlice* p : slices) {
    const DicomSlice& s = *p;
    if (s.rrIntervalMs && *s.rrIntervalMs > 0)
      rr.push_back(*s.rrIntervalMs);
    else if (s.nominalIntervalMs && *s.nominalIntervalMs > 0)
      rr.push_back(*s.nominalIntervalMs);
    else if (s.heartRateBpm && *s.heartRateBpm > 0)
      rr.push_back(60000.0 / *s.heartRateBpm);
  }
  return median(rr);
}

// Ranks of each slice's value among the distinct values, as 100 * rank / count.
std::vector<double> equallySpaced(const std::vector<double>& values) {
  std::map<double, int> rank;
  for (double v : values) rank[v] = 0;
  int r = 0;
  for (auto& [v, k] : rank) k = r++;
  std::vector<double> percent;
  for (double v : values) percent.push_back(100.0 * rank[v] / static_cast<double>(rank.size()));
  return percent;
}

// The slice's value under one key, or nothing when the slice does not carry it.
using KeyValue = std::function<std::optional<double>(const DicomSlice&)>;

bool everySlice(const Slices& slices, const KeyValue& value, std::vector<double>& out) {
  out.clear();
  for (const DicomSlice* s : slices) {
    const auto v = value(*s);
    if (!v) return false;
    out.push_back(*v);
  }
  return true;
}

double roundPercent(double p) { return std::round(p * 100.0) / 100.0; }

// Trigger times over an integer NominalInterval are off by a fraction of a percent; with
// CardiacNumberOfImages = N images per cycle, values within 0.5 % of the 100 k / N grid are
// that grid's phases.
std::vector<double> snapToGrid(std::vector<double> percent, int images) {
  for (double& p : percent) {
    const double grid = 100.0 * std::round(p * images / 100.0) / images;
    if (std::abs(p - grid) < 0.5) p = grid;
  }
  return percent;
}

}  // namespace

std::optional<double> DicomPhaseKey::scanOptionsPercent(const std::string& scanOptions) {
  // "TP" digits ["." digits] "PC", anywhere in the value (ScanOptions is multi-valued).
  for (std::size_t at = scanOptions.find("TP"); at != std::string::npos;
       at = scanOptions.find("TP", at + 1)) {
    std::size_t end = at + 2;
    auto digits = [&] {
      const std::size_t from = end;
      while (end < scanOptions.size() && std::isdigit(static_cast<unsigned char>(scanOptions[end])))
        ++end;
      return end > from;
    };
    if (!digits()) continue;
    if (end < scanOptions.size() && scanOptions[end] == '.' && (++end, !digits())) continue;
    if (scanOptions.compare(end, 2, "PC") == 0)
      return std::stod(scanOptions.substr(at + 2, end - at - 2));
  }
  return std::nullopt;
}

DicomPhaseAssignment DicomPhaseKey::assign(const std::vector<DicomSlice>& slices) {
  Slices pointers;
  for (const DicomSlice& s : slices) pointers.push_back(&s);
  return assign(pointers);
}

DicomPhaseAssignment DicomPhaseKey::assign(const std::vector<const DicomSlice*>& slices) {
  DicomPhaseAssignment a;
  a.rrIntervalMs = rrInterval(slices);
  std::vector<double> v;
  if (everySlice(
          slices, [](const DicomSlice& s) { return s.nominalPercent; }, v)) {
    a.key = "NominalPercentageOfCardiacPhase (0020,9241)";
    a.slicePercent = v;
  } else if (a.rrIntervalMs &&
             everySlice(
                 slices, [](const DicomSlice& s) { return s.triggerDelayMs; }, v)) {
    a.key = "NominalCardiacTriggerDelayTime (0020,9153) / R-R";
    for (double t : v) a.slicePercent.push_back(roundPercent(100.0 * t / *a.rrIntervalMs));
  } else if (everySlice(
                 slices, [](const DicomSlice& s) { return scanOptionsPercent(s.scanOptions); },
                 v)) {
    a.key = "ScanOptions (0018,0022) TP<pct>PC";
    a.slicePercent = v;
  } else if (everySlice(
                 slices, [](const DicomSlice& s) { return s.gePercent; }, v)) {
    a.key = "GE PctRpeakDelay (0045,xx33 GEMS_HELIOS_01)";
    a.slicePercent = v;
  } else if (everySlice(
                 slices,
                 [](const DicomSlice& s) {
                   return s.cardiacNumberOfImages > 1 ? s.triggerTimeMs : std::nullopt;
                 },
                 v)) {
    a.key = "TriggerTime (0018,1060) with CardiacNumberOfImages";
    if (a.rrIntervalMs) {
      for (double t : v) a.slicePercent.push_back(roundPercent(100.0 * t / *a.rrIntervalMs));
      a.slicePercent = snapToGrid(a.slicePercent, slices.front()->cardiacNumberOfImages);
    } else {
      a.slicePercent = equallySpaced(v);
      a.warnings.push_back(
          "no R-R interval (0020,9251, 0018,1062 or 0018,1088): phases taken "
          "as equally spaced in trigger-time order");
    }
  } else if (everySlice(
                 slices,
                 [](const DicomSlice& s) -> std::optional<double> {
                   if (!s.temporalPosition) return std::nullopt;
                   return static_cast<double>(*s.temporalPosition);
                 },
                 v)) {
    a.key = "TemporalPositionIdentifier (0020,0100)";
    a.slicePercent = equallySpaced(v);
    a.warnings.push_back(
        "phases from TemporalPositionIdentifier: R-R positions taken as "
        "equally spaced");
  } else {
    a.key = "none";
    a.slicePercent.assign(slices.size(), 0.0);
  }
  return a;
}

}  // namespace cardio
