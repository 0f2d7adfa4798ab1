#include "core/workspace/StudyIdentity.h"

#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <set>

#include "core/ParallelFor.h"
#include "core/Xxh64.h"

namespace cardio {
namespace {

using Json = nlohmann::ordered_json;
constexpr std::size_t kChunkVoxels = std::size_t(1) << 20;  // 2 MiB of int16

// Fixed decimals, with no "-0.000" for a value that rounds to zero.
std::string fixed(double v, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, v);
  std::string s = text;
  if (s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}

std::string joined(const std::vector<std::string>& items) {
  std::string s;
  for (const std::string& i : items) s += (s.empty() ? "" : ", ") + i;
  return s.empty() ? "none" : s;
}

std::uint64_t parseHash(const Json& j, const char* key) {
  const auto it = j.find(key);
  if (it == j.end()) throw IdentityFieldError(key, "is missing");
  if (!it->is_string()) throw IdentityFieldError(key, "is not a string");
  const std::string s = it->get<std::string>();
  if (s.size() != 16 || s.find_first_not_of("0123456789abcdef") != std::string::npos)
    throw IdentityFieldError(key, "is \"" + s + "\", not 16 lower-case hex digits");
  return std::stoull(s, nullptr, 16);
}

std::string parseText(const Json& j, const char* key) {
  const auto it = j.find(key);
  if (it == j.end()) throw IdentityFieldError(key, "is missing");
  if (!it->is_string()) throw IdentityFieldError(key, "is not a string");
  return it->get<std::string>();
}

}  // namespace

IdentityFieldError::IdentityFieldError(const std::string& field, const std::string& problem)
    : std::invalid_argument("field \"" + field + "\" " + problem), field(field), problem(problem) {}

std::string IdentityDifference::describe() const {
  if (field == "content")
    return "the voxel content differs (saved " + saved + ", this study " + current + ")";
  if (field == "geometry")
    return "the geometry differs (saved " + saved + "; this study " + current + ")";
  return "the " + field + " differs (saved " + saved + ", this study " + current + ")";
}

std::string StudyIdentity::geometryText(const PhaseSeries& series) {
  const VolumeGeometry& g = series.geometry();
  std::string s = std::to_string(g.dimensions[0]) + "x" + std::to_string(g.dimensions[1]) + "x" +
                  std::to_string(g.dimensions[2]) + " voxels, spacing";
  for (double v : g.spacing) s += " " + fixed(v, 4);
  s += " mm, origin";
  for (double v : g.origin) s += " " + fixed(v, 4);
  s += " mm, direction";
  for (const auto& row : g.direction)
    for (double v : row) s += " " + fixed(v, 6);
  s += ", " + std::to_string(series.size()) + " phases at";
  for (std::size_t k = 0; k < series.size(); ++k) s += " " + fixed(series.phase(k).rrPercent, 3);
  return s + " % R-R";
}

std::uint64_t StudyIdentity::contentHashOf(const PhaseSeries& series) {
  if (series.empty()) throw std::invalid_argument("study identity: the series has no phase");
  const std::size_t voxels = series.geometry().voxelCount();
  const std::size_t perPhase = (voxels + kChunkVoxels - 1) / kChunkVoxels;
  // phase count, voxel count, then one hash per chunk, phase by phase.
  std::vector<std::uint64_t> words(2 + perPhase * series.size());
  words[0] = series.size();
  words[1] = voxels;
  parallelFor(static_cast<long>(perPhase * series.size()), [&](long c) {
    const std::size_t k = c / perPhase, first = (c % perPhase) * kChunkVoxels;
    const std::size_t count = std::min(kChunkVoxels, voxels - first);
    words[2 + c] = xxh64(series.phase(k).volume.data() + first, count * sizeof(int16_t));
  });
  return xxh64(words.data(), words.size() * sizeof(std::uint64_t));
}

StudyIdentity StudyIdentity::of(const PhaseSeries& series) {
  StudyIdentity id;
  const DicomUids& uids = series.dicomUids();
  id.studyUid = uids.study;
  id.frameOfReferenceUid = uids.frameOfReference;
  const std::set<std::string> unique(uids.series.begin(), uids.series.end());
  id.seriesUids.assign(unique.begin(), unique.end());
  id.contentHash = contentHashOf(series);  // first: it refuses an empty series
  id.geometry = geometryText(series);
  id.geometryHash = xxh64(id.geometry);
  return id;
}

std::optional<IdentityDifference> StudyIdentity::differenceFrom(const StudyIdentity& saved) const {
  auto both = [](const std::string& a, const std::string& b) { return !a.empty() && !b.empty(); };
  if (both(saved.studyUid, studyUid) && saved.studyUid != studyUid)
    return IdentityDifference{"StudyInstanceUID", saved.studyUid, studyUid};
  if (!saved.seriesUids.empty() && !seriesUids.empty() && saved.seriesUids != seriesUids)
    return IdentityDifference{"SeriesInstanceUID", joined(saved.seriesUids), joined(seriesUids)};
  if (both(saved.frameOfReferenceUid, frameOfReferenceUid) &&
      saved.frameOfReferenceUid != frameOfReferenceUid)
    return IdentityDifference{"FrameOfReferenceUID", saved.frameOfReferenceUid,
                              frameOfReferenceUid};
  if (saved.geometryHash != geometryHash)
    return IdentityDifference{"geometry", saved.geometry, geometry};
  if (saved.contentHash != contentHash)
    return IdentityDifference{"content",
                              std::string(kContentHashMethod) + " " + hex64(saved.contentHash),
                              hex64(contentHash)};
  return std::nullopt;
}

std::string StudyIdentity::key() const {
  std::string all = studyUid + "\n" + frameOfReferenceUid + "\n";
  for (const std::string& s : seriesUids) all += s + "\n";
  all += hex64(geometryHash) + "\n" + hex64(contentHash);
  return hex64(xxh64(all));
}

Json StudyIdentity::toJson() const {
  return {{"study_uid", studyUid},
          {"series_uids", seriesUids},
          {"frame_of_reference_uid", frameOfReferenceUid},
          {"geometry", geometry},
          {"geometry_hash", hex64(geometryHash)},
          {"content_hash_method", kContentHashMethod},
          {"content_hash", hex64(contentHash)}};
}

StudyIdentity StudyIdentity::fromJson(const Json& j) {
  if (!j.is_object()) throw IdentityFieldError("", "is not an object");
  StudyIdentity id;
  id.studyUid = parseText(j, "study_uid");
  id.frameOfReferenceUid = parseText(j, "frame_of_reference_uid");
  const auto series = j.find("series_uids");
  if (series == j.end()) throw IdentityFieldError("series_uids", "is missing");
  if (!series->is_array()) throw IdentityFieldError("series_uids", "is not a list");
  for (const Json& uid : *series) {
    if (!uid.is_string()) throw IdentityFieldError("series_uids", "holds a non-string");
    id.seriesUids.push_back(uid.get<std::string>());
  }
  id.geometry = parseText(j, "geometry");
  id.geometryHash = parseHash(j, "geometry_hash");
  const std::string method = parseText(j, "content_hash_method");
  if (method != kContentHashMethod)
    throw IdentityFieldError("content_hash_method",
                             "is \"" + method + "\"; this build hashes " + kContentHashMethod);
  id.contentHash = parseHash(j, "content_hash");
  return id;
}

bool StudyIdentity::operator==(const StudyIdentity& o) const {
  return studyUid == o.studyUid && frameOfReferenceUid == o.frameOfReferenceUid &&
         seriesUids == o.seriesUids && geometry == o.geometry && geometryHash == o.geometryHash &&
         contentHash == o.contentHash;
}

}  // namespace cardio
