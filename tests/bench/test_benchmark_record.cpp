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

TEST(BenchmarkRecord, RecordsReadBackFromAJsonRunSkippingSummaries) {
  const auto path = std::filesystem::temp_directory_path() / "cardio4d_bench_records.jsonl";
  BenchmarkRecord r = rec("hwrc", 0.5, 20, 0.4);
  r.width = 800;
  r.height = 600;
  r.jitter = "on";
  r.earlyTermination = 0.99;
  r.search = true;
  {
    std::ofstream out(path);
    out << r.toJson() << "\n{\"summary\":true,\"dataset\":\"phantom\"}\n";
  }
  const auto back = readBenchmarkRecords(path.string());
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].mapper, "hwrc");
  EXPECT_EQ(back[0].height, 600);
  EXPECT_DOUBLE_EQ(back[0].rmse, 0.4);
  EXPECT_EQ(back[0].jitter, "on");
  EXPECT_DOUBLE_EQ(back[0].earlyTermination, 0.99);
  EXPECT_TRUE(back[0].search);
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
