#pragma once
// What makes a study this study and not another, so that work saved for one (a workspace; later
// a motion-field cache) is never applied to another one that happens to sit at the same path:
//   DICOM UIDs  StudyInstanceUID, the phases' SeriesInstanceUIDs and FrameOfReferenceUID, where
//               the series came from DICOM (PhaseSeries::dicomUids; empty otherwise)
//   geometry    the grid (dimensions, spacing, origin, direction; mm rounded to 0.1 um,
//               direction to 1e-6) and the phases (count, R-R positions to 0.001 %), as one
//               canonical text and its XXH64
//   content     a hash of every voxel of every phase: the int16 HU of each phase cut into
//               chunks of 2^20 voxels (2 MiB), each chunk hashed with XXH64 (seed 0) on its own
//               thread, then XXH64 over the phase count, the voxel count and the chunk hashes in
//               order (8 bytes each, little-endian). A tree of XXH64 ("xxh64-tree-2MiB"):
//               not cryptographic, but one changed voxel changes it (with probability 1 - 2^-64)
// Two identities are the same study when every UID present on both sides is equal and the
// geometry and content hashes are equal; differenceFrom names the first field that is not.
#include <cstdint>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/PhaseSeries.h"

namespace cardio {

// Why two identities are not the same study: `field` is "StudyInstanceUID",
// "SeriesInstanceUID", "FrameOfReferenceUID", "geometry" or "content"; `saved` and `current`
// the two values as text.
struct IdentityDifference {
  std::string field, saved, current;
  // "the voxel content differs (saved xxh64 ..., this study ...)".
  std::string describe() const;
};

// A wrong field of an identity's JSON: `field` is its key ("content_hash"), what() says what is
// wrong.
struct IdentityFieldError : std::invalid_argument {
  IdentityFieldError(const std::string& field, const std::string& problem);
  std::string field, problem;
};

struct StudyIdentity {
  static constexpr const char* kContentHashMethod = "xxh64-tree-2MiB";

  std::string studyUid, frameOfReferenceUid;
  std::vector<std::string> seriesUids;  // sorted, unique
  std::string geometry;                 // canonical text (geometryText)
  std::uint64_t geometryHash = 0;       // xxh64(geometry)
  std::uint64_t contentHash = 0;        // contentHashOf

  // Hashes every voxel (parallel; about 10 GB/s on a few cores, docs/MEASUREMENTS.md). Throws
  // std::invalid_argument for an empty series.
  static StudyIdentity of(const PhaseSeries& series);
  static std::string geometryText(const PhaseSeries& series);
  static std::uint64_t contentHashOf(const PhaseSeries& series);

  // nullopt when `saved` may be taken for this study, else the first field that differs, in the
  // order StudyInstanceUID, SeriesInstanceUID, FrameOfReferenceUID, geometry, content.
  std::optional<IdentityDifference> differenceFrom(const StudyIdentity& saved) const;
  // 16 hex digits over every field: a key for caches of work derived from this study.
  std::string key() const;

  nlohmann::ordered_json toJson() const;
  // Throws IdentityFieldError naming the field: missing, of the wrong type, a hash that is not
  // 16 hex digits, a content hash of another method than kContentHashMethod.
  static StudyIdentity fromJson(const nlohmann::ordered_json& j);

  bool operator==(const StudyIdentity& o) const;
  bool operator!=(const StudyIdentity& o) const { return !(*this == o); }
};

}  // namespace cardio
