// The header parser and the whole import on mutated bytes of real DICOM files (one our writer
// made, and pydicom's CT_small.dcm when present): a bounded, seeded set of cases, each either
// loading or refused with std::invalid_argument; never a crash, a hang or another exception.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>

#include "io/dicom/DicomSeriesReader.h"
#include "io/dicom/DicomSeriesWriter.h"
#include "support/DicomTestSeries.h"
#include "support/TempDir.h"

namespace cardio {
namespace {

namespace fs = std::filesystem;

constexpr int kCasesPerFile = 400;

std::string bytesOf(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Flips 1..8 bytes, mostly within the header (where lengths, VRs and tags are), sometimes
// truncates; the first 132 bytes (preamble, "DICM") are kept a third of the time so that most
// cases reach the parser proper.
std::string mutate(std::string bytes, std::size_t headerEnd, std::mt19937& random) {
  std::uniform_int_distribution<int> count(1, 8), byte(0, 255), kind(0, 9);
  const std::size_t from = kind(random) < 3 ? 132 : 0;
  for (int n = count(random); n > 0; --n) {
    const std::size_t end = kind(random) < 8 ? std::min(headerEnd, bytes.size()) : bytes.size();
    std::uniform_int_distribution<std::size_t> at(from, end - 1);
    bytes[at(random)] = static_cast<char>(byte(random));
  }
  if (kind(random) == 0)
    bytes.resize(std::uniform_int_distribution<std::size_t>(0, bytes.size())(random));
  return bytes;
}

struct Outcome {
  int loaded = 0, refused = 0;
};

Outcome fuzz(const std::string& original, std::uint32_t seed, const TempDir& dir) {
  const std::string bytes = bytesOf(original);
  const std::size_t pixelData = bytes.rfind(std::string("\xe0\x7f\x10\x00", 4));
  const std::size_t headerEnd = pixelData == std::string::npos ? bytes.size() : pixelData + 12;
  std::mt19937 random(seed);
  Outcome o;
  const std::string file = dir.file("case.dcm");
  for (int c = 0; c < kCasesPerFile; ++c) {
    std::ofstream(file, std::ios::binary | std::ios::trunc) << mutate(bytes, headerEnd, random);
    try {
      DicomSeriesReader::read(file);
      ++o.loaded;
    } catch (const std::invalid_argument&) {
      ++o.refused;
    } catch (const std::exception& e) {
      ADD_FAILURE() << "case " << c << ": " << typeid(e).name() << ": " << e.what();
    }
  }
  return o;
}

TEST(DicomFuzz, OurOwnSliceMutated) {
  TempDir dir("dicom_fuzz");
  const std::vector<std::string> files =
      DicomSeriesWriter(DicomExportOptions()).write(phantomSeries(1), dir.file("one"));
  const Outcome o = fuzz(files[5], 1, dir);
  std::cout << "mutated slice: " << o.loaded << " loaded, " << o.refused << " refused\n";
  EXPECT_EQ(o.loaded + o.refused, kCasesPerFile);
  // The mutations reach both outcomes: some damage is harmless (a description byte), some not.
  EXPECT_GT(o.loaded, 0);
  EXPECT_GT(o.refused, 0);
}

TEST(DicomFuzz, PydicomCtSmallMutated) {
  const std::string ct = std::string(CARDIO4D_SAMPLE_DIR) + "/pydicom/CT_small.dcm";
  if (!fs::exists(ct)) GTEST_SKIP() << ct << " missing: run scripts/fetch-sample-data.sh";
  TempDir dir("dicom_fuzz");
  const Outcome o = fuzz(ct, 2, dir);
  std::cout << "mutated CT_small: " << o.loaded << " loaded, " << o.refused << " refused\n";
  EXPECT_EQ(o.loaded + o.refused, kCasesPerFile);
  EXPECT_GT(o.loaded, 0);
  EXPECT_GT(o.refused, 0);
}

}  // namespace
}  // namespace cardio
