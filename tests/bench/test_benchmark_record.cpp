#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "bench/BenchmarkRecord.h"

using namespace cardio;

static BenchmarkRecord rec(const std::string& mapper, double step, double ms, double rmse) {
  BenchmarkRecord r;
  r.suite = "raycast";
  r.dataset = "phantom";
  r.mapper = mapper;
  r.step = step;
  r.ms = ms;
  r.rmse = rmse;
  return r;
}

TEST(BenchmarkRecord, FastestWithinIgnoresSettingsOverTheErrorBound) {
  const std::vector<BenchmarkRecord> rs = {rec("hwrc", 2, 5, 3.0), rec("hwrc", 1, 10, 0.9),
                                           rec("hwrc", 0.5, 20, 0.4), rec("vtk-gpu", 1, 12, 1.5),
                                           rec("vtk-gpu", 0.5, 30, 0.8)};
  const auto best = fastestWithin(rs, "phantom", "hwrc", 1.0);
  ASSERT_TRUE(best);
  EXPECT_DOUBLE_EQ(best->step, 1);
  // hwrc at 10 ms vs vtk-gpu at 30 ms (its 12 ms setting misses the bound): 3x at matched error.
  const auto ratio = matchedErrorRatio(rs, "phantom", "hwrc", "vtk-gpu", 1.0);
  ASSERT_TRUE(ratio);
  EXPECT_DOUBLE_EQ(*ratio, 3.0);
  EXPECT_FALSE(matchedErrorRatio(rs, "phantom", "hwrc", "vtk-gpu", 0.1));
  EXPECT_FALSE(fastestWithin(rs, "head", "hwrc", 1.0));
}

TEST(BenchmarkRecord, JsonCarriesTheContractKeys) {
  BenchmarkRecord r = rec("softrc", 0.5, 40, 0.3);
  r.width = r.height = 800;
  const auto j = nlohmann::json::parse(r.toJson());
  for (const char* key :
       {"suite", "dataset", "mapper", "step", "size", "ms", "fps", "rmse", "max_err", "psnr"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_DOUBLE_EQ(j["fps"].get<double>(), 25.0);
  EXPECT_EQ(j["size"], "800x800");
}

TEST(BenchmarkRecord, CommonBoundFallsBackToTheErrorBothReach) {
  const std::vector<BenchmarkRecord> rs = {rec("softrc", 2, 50, 7.1), rec("softrc", 0.5, 200, 0.9),
                                           rec("vtk-cpu", 1, 40, 9.0),
                                           rec("vtk-cpu", 0.25, 100, 7.6)};
  EXPECT_DOUBLE_EQ(*commonRmseBound(rs, "phantom", "softrc", "vtk-cpu", 1.0), 7.6);
  // At 7.6 softrc's step 2 (50 ms) beats vtk-cpu's step 0.25 (100 ms): 2x at matched error.
  EXPECT_DOUBLE_EQ(*matchedErrorRatio(rs, "phantom", "softrc", "vtk-cpu", 7.6), 2.0);
  EXPECT_DOUBLE_EQ(*commonRmseBound(rs, "phantom", "softrc", "vtk-cpu", 8.0), 8.0);
  EXPECT_FALSE(commonRmseBound(rs, "phantom", "softrc", "hwrc", 1.0));
}

TEST(BenchmarkRecord, RecordsReadBackFromAJsonRunSkippingSummaries) {
  const auto path = std::filesystem::temp_directory_path() / "cardio4d_bench_records.jsonl";
  BenchmarkRecord r = rec("hwrc", 0.5, 20, 0.4);
  r.width = 800;
  r.height = 600;
  {
    std::ofstream out(path);
    out << r.toJson() << "\n{\"summary\":true,\"dataset\":\"phantom\"}\n";
  }
  const auto back = readBenchmarkRecords(path.string());
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].mapper, "hwrc");
  EXPECT_EQ(back[0].height, 600);
  EXPECT_DOUBLE_EQ(back[0].rmse, 0.4);
  {
    std::ofstream out(path);
    out << "{\"mapper\": 3}\n";
  }
  try {
    readBenchmarkRecords(path.string());
    FAIL() << "a malformed line must be refused";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("line 1"), std::string::npos);
  }
  std::filesystem::remove(path);
  EXPECT_THROW(readBenchmarkRecords(path.string()), std::invalid_argument);
}
