// `--nan` as a user runs it: `info` on a float file with NaN loads it with a warning that counts
// the replaced voxels, `--nan refuse` exits 2 naming the file, and a bad value is a usage error.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "support/CliRun.h"
#include "support/TempDir.h"

namespace {

using cardio::cardio4d;
using cardio::CliRun;
using cardio::slurp;
using cardio::TempDir;

// 4x4x2 float NRRD, HU 30 except three NaN and one -Inf.
std::string writeNanNrrd(const TempDir& dir) {
  std::vector<float> voxels(32, 30.0f);
  voxels[0] = voxels[5] = voxels[31] = std::numeric_limits<float>::quiet_NaN();
  voxels[9] = -std::numeric_limits<float>::infinity();
  const std::string path = dir.file("holes.nrrd");
  std::ofstream(path, std::ios::binary)
      << "NRRD0004\ntype: float\ndimension: 3\nsizes: 4 4 2\nendian: little\nencoding: raw\n\n"
      << std::string(reinterpret_cast<const char*>(voxels.data()), voxels.size() * sizeof(float));
  return path;
}

TEST(CliNan, InfoReplacesAndCountsByDefault) {
  TempDir dir;
  const CliRun run = cardio4d("info '" + writeNanNrrd(dir) + "' --json", dir);
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.err.find("4 of 32 voxels"), std::string::npos) << run.err;
  EXPECT_NE(run.out.find("\"hu_min\":30"), std::string::npos) << run.out;
}

TEST(CliNan, RefuseExitsTwoNamingTheFile) {
  TempDir dir;
  const CliRun run = cardio4d("info '" + writeNanNrrd(dir) + "' --nan refuse", dir);
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.err.find("holes.nrrd"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("NaN"), std::string::npos) << run.err;
  const CliRun bad = cardio4d("info '" + writeNanNrrd(dir) + "' --nan zero", dir);
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("--nan expects replace or refuse"), std::string::npos) << bad.err;
}

}  // namespace
