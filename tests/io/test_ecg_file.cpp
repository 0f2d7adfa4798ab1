#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <stdexcept>
#include <string>
#include <unistd.h>

#include "ecg/SyntheticEcg.h"
#include "io/ecg/EcgFile.h"

using namespace cardio;
namespace fs = std::filesystem;

namespace {

const std::string kRecord208 = std::string(CARDIO4D_SAMPLE_DIR) + "/mitdb208/208";

class EcgFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("cardio4d_ecg_file_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::string write(const std::string& name, const std::string& bytes) const {
    std::ofstream(path(name), std::ios::binary) << bytes;
    return path(name);
  }

  fs::path dir_;
};

// Little-endian int16 samples.
std::string format16(const std::vector<int>& values) {
  std::string bytes;
  for (int v : values) {
    bytes += static_cast<char>(v & 0xFF);
    bytes += static_cast<char>((v >> 8) & 0xFF);
  }
  return bytes;
}

// Pairs of 12-bit samples in three bytes (WFDB format 212).
std::string format212(const std::vector<int>& values) {
  std::string bytes;
  for (std::size_t i = 0; i < values.size(); i += 2) {
    const int a = values[i] & 0xFFF;
    const int b = i + 1 < values.size() ? values[i + 1] & 0xFFF : 0;
    bytes += static_cast<char>(a & 0xFF);
    bytes += static_cast<char>(((a >> 8) & 0x0F) | ((b >> 4) & 0xF0));
    if (i + 1 < values.size()) bytes += static_cast<char>(b & 0xFF);
  }
  return bytes;
}

// The error message of `read`, which must throw std::invalid_argument.
template <typename F>
std::string errorOf(F read) {
  try {
    read();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  ADD_FAILURE() << "no std::invalid_argument thrown";
  return "";
}

}  // namespace

TEST_F(EcgFileTest, ReadsMitBih208FromWfdbAndCsvAlike) {
  // Like the head CT test: a machine without the samples says so and skips, never fails.
  if (!fs::exists(kRecord208 + ".hea"))
    GTEST_SKIP() << kRecord208 << ".hea missing: run scripts/fetch-sample-data.sh";
  const EcgSignal wfdb = readEcgFile(kRecord208 + ".hea");
  EXPECT_EQ(wfdb.millivolts.size(), 108000u);
  EXPECT_EQ(wfdb.sampleRateHz, 360);
  EXPECT_EQ(wfdb.lead, "MLII");
  EXPECT_NEAR(wfdb.durationS(), 300, 1e-9);
  const auto [lo, hi] = std::minmax_element(wfdb.millivolts.begin(), wfdb.millivolts.end());
  EXPECT_GT(*lo, -5);
  EXPECT_LT(*hi, 5);
  EXPECT_GT(*hi - *lo, 1) << "QRS complexes of a millivolt or more";
  EXPECT_DOUBLE_EQ(wfdb.millivolts[0], (975 - 1024) / 200.0);

  const EcgSignal csv = readEcgFile(kRecord208 + ".csv");
  ASSERT_EQ(csv.millivolts.size(), wfdb.millivolts.size());
  EXPECT_EQ(csv.sampleRateHz, 360);
  double worst = 0;
  for (std::size_t i = 0; i < csv.millivolts.size(); ++i)
    worst = std::max(worst, std::abs(csv.millivolts[i] - wfdb.millivolts[i]));
  EXPECT_LE(worst, 0.001);

  EXPECT_EQ(readEcgFile(kRecord208 + ".dat", {"mlii"}).millivolts, wfdb.millivolts);
  const std::string noLead = errorOf([] { readWfdb(kRecord208 + ".hea", "V5"); });
  EXPECT_NE(noLead.find("208.hea"), std::string::npos) << noLead;
  EXPECT_NE(noLead.find("MLII"), std::string::npos) << "lists the leads: " << noLead;
}

TEST_F(EcgFileTest, RoundTripsASyntheticSignalThroughWfdbAndCsv) {
  SyntheticEcgOptions o;
  o.duration = 10;
  o.pvc = 0.2;
  EcgSignal s = SyntheticEcg(o).generate();
  s.lead = "synthetic II";
  for (const double gain : {200.0, 1000.0}) {
    writeWfdb(s, path("syn.hea"), gain);
    const EcgSignal back = readEcgFile(path("syn.hea"));
    ASSERT_EQ(back.millivolts.size(), s.millivolts.size());
    EXPECT_EQ(back.sampleRateHz, s.sampleRateHz);
    EXPECT_EQ(back.lead, "synthetic II");
    double worst = 0;
    for (std::size_t i = 0; i < s.millivolts.size(); ++i)
      worst = std::max(worst, std::abs(back.millivolts[i] - s.millivolts[i]));
    EXPECT_LE(worst, 0.5 / gain + 1e-12) << "gain " << gain;
    EXPECT_GT(worst, 0.25 / gain) << "quantised, not copied";
  }
  writeEcgCsv(s, path("syn.csv"));
  const EcgSignal csv = readEcgFile(path("syn.csv"));
  ASSERT_EQ(csv.millivolts.size(), s.millivolts.size());
  EXPECT_EQ(csv.sampleRateHz, 500);
  EXPECT_EQ(csv.lead, "mV");
  for (std::size_t i = 0; i < s.millivolts.size(); ++i)
    ASSERT_NEAR(csv.millivolts[i], s.millivolts[i], 1e-7);

  o.rate = 333.3;  // not an integer: recovered from the time column to the printed precision
  o.duration = 3;
  writeEcgCsv(SyntheticEcg(o).generate(), path("odd.csv"));
  EXPECT_NEAR(readEcgFile(path("odd.csv")).sampleRateHz, 333.3, 1e-4);
}

TEST_F(EcgFileTest, ReadsFormat212OffsetsUnitsAndCsvLeads) {
  // Two signals in one format-212 file: frame k holds (a[k], b[k]).
  const std::vector<int> a{0, 100, -100, 2047, -2047, 5}, b{-1, 50, 1000, -500, 0, 7};
  std::vector<int> frames;
  for (std::size_t k = 0; k < a.size(); ++k) frames.insert(frames.end(), {a[k], b[k]});
  write("two.dat", format212(frames));
  write("two.hea",
        "# a comment\ntwo 2 250 6\ntwo.dat 212 100(0)/mV 12 0 0 0 0 I\n"
        "two.dat 212 200(10)/uV 12 0 0 0 0 lead II\n");
  const EcgSignal first = readWfdb(path("two.hea"));
  const EcgSignal second = readWfdb(path("two.hea"), "lead II");
  ASSERT_EQ(first.millivolts.size(), 6u);
  ASSERT_EQ(second.millivolts.size(), 6u);
  EXPECT_EQ(first.sampleRateHz, 250);
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_DOUBLE_EQ(first.millivolts[k], a[k] / 100.0);
    EXPECT_DOUBLE_EQ(second.millivolts[k], (b[k] - 10) / 200.0 / 1000.0);  // uV -> mV
  }
  // Format 16 after a 4-byte prelude, ADC zero as the baseline, no sample count (file size).
  write("off.dat", "JUNK" + format16({1024, 1224, 824, -3000}));
  write("off.hea", "off 1 128\noff.dat 16+4 200 11 1024 0 0 0 V\n");
  const EcgSignal offset = readEcgFile(path("off.hea"));
  ASSERT_EQ(offset.millivolts.size(), 4u);
  EXPECT_EQ(offset.sampleRateHz, 128);
  EXPECT_DOUBLE_EQ(offset.millivolts[1], 1.0);
  EXPECT_DOUBLE_EQ(offset.millivolts[2], -1.0);
  EXPECT_DOUBLE_EQ(offset.millivolts[3], (-3000 - 1024) / 200.0);
  // A single-column CSV with the rate given.
  write("column.csv", "mV\n0.5\n-0.25\n1\n");
  const EcgSignal column = readEcgFile(path("column.csv"), {"", 200});
  EXPECT_EQ(column.millivolts, (std::vector<double>{0.5, -0.25, 1}));
  EXPECT_EQ(column.sampleRateHz, 200);
  // Several leads and a beat-label column: the lead is picked by its header.
  write("leads.csv", "Time (s),MLII,V5,label\r\n0,1,2,N\r\n0.5,3,4,V\r\n");
  const EcgSignal v5 = readEcgFile(path("leads.csv"), {"v5"});
  EXPECT_EQ(v5.millivolts, (std::vector<double>{2, 4}));
  EXPECT_EQ(v5.sampleRateHz, 2);
  EXPECT_EQ(v5.lead, "V5");
  EXPECT_EQ(readEcgFile(path("leads.csv")).millivolts, (std::vector<double>{1, 3}));
}

TEST_F(EcgFileTest, RejectsBadInputNamingTheFile) {
  const std::string good = "rec 1 360 4\nrec.dat 16 200(0)/mV 16 0 0 0 0 MLII\n";
  const std::string fourSamples = format16({1, 2, 3, 4});
  struct Case {
    std::string what, hea, dat, expect;
  };
  const std::vector<Case> wfdb{
      {"missing .dat", good, "", "cannot open signal file"},
      {"truncated .dat", good, format16({1, 2, 3}), "truncated"},
      {"unknown format", "rec 1 360 4\nrec.dat 311 200/mV 16 0 0 0 0 x\n", fourSamples,
       "format 311"},
      {"gain of 0", "rec 1 360 4\nrec.dat 16 0(0)/mV 16 0 0 0 0 x\n", fourSamples, "gain is 0"},
      {"zero rate", "rec 1 0 4\nrec.dat 16 200/mV 16 0 0 0 0 x\n", fourSamples, "positive"},
      {"negative rate", "rec 1 -360 4\nrec.dat 16 200/mV 16 0 0 0 0 x\n", fourSamples, "positive"},
      {"empty header", "", fourSamples, "empty"},
      {"missing signal line", "rec 2 360 4\nrec.dat 16 200/mV 16 0 0 0 0 x\n", fourSamples,
       "signal lines"},
      {"bad units", "rec 1 360 4\nrec.dat 16 200/mmHg 16 0 0 0 0 x\n", fourSamples, "mmHg"},
      {"missing sample", good, format16({1, -32768, 3, 4}), "missing"},
  };
  for (const Case& c : wfdb) {
    fs::remove(path("rec.dat"));
    write("rec.hea", c.hea);
    if (!c.dat.empty()) write("rec.dat", c.dat);
    const std::string message = errorOf([&] { readEcgFile(path("rec.hea")); });
    EXPECT_NE(message.find("rec."), std::string::npos) << c.what << ": " << message;
    EXPECT_NE(message.find(c.expect), std::string::npos) << c.what << ": " << message;
  }

  const std::vector<std::pair<std::string, std::string>> csv{
      {"", "empty"},
      {"\n  \n", "empty"},
      {"time_s,mV\n0,0.1\n0.002,abc\n", "'abc' is not a number"},
      {"time_s,mV\n0,0.1\n0.002,nan\n", "not a finite number"},
      {"time_s,mV\n0,0.1\n0,0.2\n", "positive"},
      {"time_s,mV\n0.004,0.1\n0.002,0.2\n0,0.3\n", "positive"},
      {"time_s,mV\n0,0.1\n0.002,0.2\n0.005,0.1\n0.006,0.1\n", "evenly spaced"},
      {"time_s,mV\n0,0.1\n0.002\n", "expected 2"},
      {"mV\n0.1\n0.2\n", "sample rate must be given"},
      {"time_s,mV\n", "no samples"},
      {"time_s,mV\n0,0.1\n", "too few"},
  };
  for (const auto& [text, expect] : csv) {
    write("bad.csv", text);
    const std::string message = errorOf([&] { readEcgFile(path("bad.csv")); });
    EXPECT_NE(message.find("bad.csv"), std::string::npos) << text << ": " << message;
    EXPECT_NE(message.find(expect), std::string::npos) << text << ": " << message;
  }
  write("col.csv", "mV\n0.1\n");
  EXPECT_NE(errorOf([&] {
              readEcgFile(path("col.csv"), {"", -360});
            }).find("col.csv"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { readEcgFile(path("col.csv"), {"V5"}); }).find("'V5'"), std::string::npos);
  EXPECT_NE(errorOf([&] { readEcgFile(path("nothing.csv")); }).find("nothing.csv"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { readEcgFile(path("ecg.txt")); }).find("ecg.txt"), std::string::npos);

  EcgSignal s;
  s.sampleRateHz = 360;
  s.millivolts = {0.1, 40.0};
  EXPECT_NE(errorOf([&] { writeWfdb(s, path("big.hea")); }).find("big.hea"), std::string::npos)
      << "40 mV does not fit int16 at 1000 adu/mV";
  EXPECT_THROW(writeWfdb(s, path("big.txt")), std::invalid_argument);
  EXPECT_THROW(writeEcgCsv(s, path("no/such/dir/x.csv")), std::runtime_error);
}

TEST_F(EcgFileTest, GarbageNeverCrashes) {
  std::mt19937 random(2003);
  const std::string header =
      "rec 2 360 6\nrec.dat 212 200(1024)/mV 12 1024 0 0 0 MLII\n"
      "rec.dat 212 200/uV 12 0 0 0 0 V5\n";
  const std::string csv = "time_s,mV\n0.000,0.1\n0.002,-0.2\n0.004,0.3\n";
  const std::string alphabet = "0123456789 .,-+()/x:#\n\tmVuaeEn~\x01\xff";
  int accepted = 0, refused = 0;
  auto attempt = [&](const std::string& file) {
    try {
      const EcgSignal s = readEcgFile(file);
      s.validate();  // whatever comes back is a usable signal
      ++accepted;
    } catch (const std::invalid_argument&) {
      ++refused;
    }
  };
  auto mutate = [&](std::string text) {
    const int edits = 1 + random() % 4;
    for (int e = 0; e < edits; ++e)
      text[random() % text.size()] = alphabet[random() % alphabet.size()];
    return text;
  };
  auto bytes = [&](std::size_t n) {
    std::string b(n, '\0');
    for (char& c : b) c = static_cast<char>(random() % 256);
    return b;
  };
  for (int i = 0; i < 300; ++i) {
    write("rec.hea", i % 3 == 0 ? bytes(random() % 200) : mutate(header));
    write("rec.dat", bytes(random() % 24));
    attempt(path("rec.hea"));
    write("rec.csv", i % 3 == 0 ? bytes(random() % 200) : mutate(csv));
    attempt(path("rec.csv"));
  }
  EXPECT_EQ(accepted + refused, 600);
  EXPECT_GT(accepted, 0) << "some mutations are harmless";
  EXPECT_GT(refused, 300);
}
