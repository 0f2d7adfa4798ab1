// A study's identity: XXH64 against the spec's published values and against the system's own
// libxxhash (dlopen, the library apt itself links), the content hash against the documented
// tree recomputed here with that library, and each kind of difference named.
#include <dlfcn.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <random>

#include "core/Xxh64.h"
#include "core/workspace/StudyIdentity.h"

namespace cardio {
namespace {

using SystemXxh64 = unsigned long long (*)(const void*, std::size_t, unsigned long long);

// XXH64 from Debian's libxxhash0 (a dependency of apt: present on every Debian 12), or null.
SystemXxh64 systemXxh64() {
  static void* lib = dlopen("libxxhash.so.0", RTLD_NOW);
  return lib ? reinterpret_cast<SystemXxh64>(dlsym(lib, "XXH64")) : nullptr;
}

TEST(Xxh64, MatchesThePublishedValues) {
  EXPECT_EQ(hex64(xxh64("")), "ef46db3751d8e999");
  EXPECT_EQ(hex64(xxh64("abc")), "44bc2cf5ad770999");
  // python-xxhash's README: 39 bytes, through the 32-byte stripes and every tail.
  EXPECT_EQ(hex64(xxh64("Nobody inspects the spammish repetition")), "fbcea83c8a378bf1");
}

TEST(Xxh64, MatchesTheSystemLibraryOnEveryLengthAndSeed) {
  const SystemXxh64 reference = systemXxh64();
  if (!reference) GTEST_SKIP() << "libxxhash.so.0 not found";
  std::mt19937_64 random(17);
  std::vector<unsigned char> bytes(4099);
  for (auto& b : bytes) b = static_cast<unsigned char>(random());
  for (std::size_t n = 0; n < bytes.size(); n += 1 + n / 16) {
    const std::uint64_t seed = random();
    EXPECT_EQ(xxh64(bytes.data(), n, seed), reference(bytes.data(), n, seed)) << n;
  }
}

// Three phases of 130 x 100 x 90 voxels: 1.17 Mi voxels each, so each phase is a whole chunk
// and a partial one.
PhaseSeries series(std::uint32_t seed = 5) {
  VolumeGeometry g;
  g.dimensions = {130, 100, 90};
  g.spacing = {0.7, 0.7, 1.25};
  g.origin = {-45.5, -35, 12.25};
  PhaseSeries s(800);
  std::mt19937 random(seed);
  for (int k = 0; k < 3; ++k) {
    Volume v(g);
    for (std::size_t i = 0; i < v.voxelCount(); ++i)
      v.data()[i] = static_cast<int16_t>(random() % 4096 - 1024);
    s.add(std::move(v), 30.0 * k);
  }
  return s;
}

TEST(StudyIdentity, ContentHashIsTheDocumentedTreeOfXxh64) {
  const SystemXxh64 reference = systemXxh64();
  if (!reference) GTEST_SKIP() << "libxxhash.so.0 not found";
  const PhaseSeries s = series();
  const std::size_t voxels = s.geometry().voxelCount(), chunk = 1u << 20;
  std::vector<std::uint64_t> words{s.size(), voxels};
  for (std::size_t k = 0; k < s.size(); ++k)
    for (std::size_t first = 0; first < voxels; first += chunk)
      words.push_back(
          reference(s.phase(k).volume.data() + first, 2 * std::min(chunk, voxels - first), 0));
  ASSERT_EQ(words.size(), 2u + 3 * 2);
  EXPECT_EQ(StudyIdentity::contentHashOf(s), reference(words.data(), 8 * words.size(), 0));
}

TEST(StudyIdentity, OneVoxelAGeometryOrAUidMakesAnotherStudy) {
  const PhaseSeries a = series();
  const StudyIdentity id = StudyIdentity::of(a);
  EXPECT_FALSE(id.differenceFrom(StudyIdentity::of(series())));  // deterministic

  PhaseSeries voxel = series();
  const_cast<int16_t*>(voxel.phase(2).volume.data())[777777] ^= 1;
  const auto content = StudyIdentity::of(voxel).differenceFrom(id);
  ASSERT_TRUE(content);
  EXPECT_EQ(content->field, "content");
  EXPECT_NE(content->describe().find("the voxel content differs (saved xxh64-tree-2MiB " +
                                     hex64(id.contentHash)),
            std::string::npos)
      << content->describe();

  StudyIdentity shifted = id;
  PhaseSeries moved(800);
  for (std::size_t k = 0; k < a.size(); ++k) {
    Volume v = a.phase(k).volume;
    VolumeGeometry g = v.geometry();
    g.origin[2] += 0.01;  // the same voxels 10 um further up
    Volume w(g);
    std::copy(v.data(), v.data() + v.voxelCount(), w.data());
    moved.add(std::move(w), a.phase(k).rrPercent);
  }
  shifted = StudyIdentity::of(moved);
  EXPECT_EQ(shifted.contentHash, id.contentHash);
  const auto geometry = shifted.differenceFrom(id);
  ASSERT_TRUE(geometry);
  EXPECT_EQ(geometry->field, "geometry");
  EXPECT_NE(geometry->describe().find("origin -45.5000 -35.0000 12.2500 mm"), std::string::npos)
      << geometry->describe();
  EXPECT_NE(geometry->describe().find("12.2600"), std::string::npos) << geometry->describe();

  StudyIdentity dicom = id, other = id;
  dicom.studyUid = "1.2.3";
  other.studyUid = "1.2.4";
  EXPECT_EQ(other.differenceFrom(dicom)->field, "StudyInstanceUID");
  EXPECT_FALSE(id.differenceFrom(dicom));  // a UID on one side only: content and geometry decide
  other = dicom;
  other.seriesUids = {"1.2.3.9"};
  dicom.seriesUids = {"1.2.3.1", "1.2.3.2"};
  EXPECT_EQ(other.differenceFrom(dicom)->field, "SeriesInstanceUID");
  other = dicom;
  dicom.frameOfReferenceUid = "1.2.3.100";
  other.frameOfReferenceUid = "1.2.3.101";
  EXPECT_EQ(other.differenceFrom(dicom)->field, "FrameOfReferenceUID");
}

TEST(StudyIdentity, TakesTheSeriesDicomUidsAndRoundTripsThroughJson) {
  PhaseSeries s = series();
  s.setDicomUids({"1.2.3", {"1.2.3.2", "1.2.3.1", "1.2.3.2"}, "1.2.3.100"});
  const StudyIdentity id = StudyIdentity::of(s);
  EXPECT_EQ(id.studyUid, "1.2.3");
  EXPECT_EQ(id.seriesUids, (std::vector<std::string>{"1.2.3.1", "1.2.3.2"}));
  EXPECT_EQ(id.frameOfReferenceUid, "1.2.3.100");
  EXPECT_EQ(id.geometryHash, xxh64(id.geometry));
  const StudyIdentity back = StudyIdentity::fromJson(id.toJson());
  EXPECT_EQ(back, id);
  EXPECT_EQ(back.key(), id.key());
  EXPECT_EQ(id.key().size(), 16u);
  StudyIdentity other = id;
  other.contentHash ^= 1u << 20;
  EXPECT_NE(other.key(), id.key());
}

}  // namespace
}  // namespace cardio
