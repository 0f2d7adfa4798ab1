// A transfer function saved by the editor reloads bit for bit; a malformed file is refused with
// the file's name and what is wrong; saving replaces the file atomically.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <random>
#include <stdexcept>

#include "core/raycast/TransferFunctionEdit.h"
#include "io/PresetLibrary.h"
#include "io/export/TransferFunctionFile.h"
#include "support/TempDir.h"

namespace cardio {
namespace {

namespace fs = std::filesystem;

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void expectIdentical(const TransferFunction& a, const TransferFunction& b) {
  EXPECT_TRUE(sameBits(a.unitDistanceMm(), b.unitDistanceMm()));
  ASSERT_EQ(a.opacityNodes().size(), b.opacityNodes().size());
  ASSERT_EQ(a.colorNodes().size(), b.colorNodes().size());
  for (std::size_t i = 0; i < a.opacityNodes().size(); ++i) {
    EXPECT_TRUE(sameBits(a.opacityNodes()[i].hu, b.opacityNodes()[i].hu)) << i;
    EXPECT_TRUE(sameBits(a.opacityNodes()[i].value[0], b.opacityNodes()[i].value[0])) << i;
  }
  for (std::size_t i = 0; i < a.colorNodes().size(); ++i) {
    EXPECT_TRUE(sameBits(a.colorNodes()[i].hu, b.colorNodes()[i].hu)) << i;
    for (int c = 0; c < 3; ++c)
      EXPECT_TRUE(sameBits(a.colorNodes()[i].value[c], b.colorNodes()[i].value[c])) << i;
  }
}

TEST(TransferFunctionFile, AnEditedFunctionReloadsBitForBit) {
  // Values with full mantissas, as dragging leaves them, not the round numbers of the presets.
  std::mt19937_64 random(13);
  std::uniform_real_distribution<double> hu(-1024, 3071), unit(0, 1);
  TransferFunctionEdit edit(PresetLibrary::standard().transferFunction("cardiac"));
  for (int i = 0; i < 40; ++i) {
    edit.addOpacityPoint(hu(random), unit(random));
    edit.addColorStop(hu(random), {unit(random), unit(random), unit(random)});
  }
  edit.moveOpacityPoint(3, hu(random), unit(random));
  edit.recolorStop(5, {unit(random), unit(random), unit(random)});
  TransferFunction tf(0.7312345678901234);
  for (const auto& n : edit.transferFunction().opacityNodes()) tf.addOpacity(n.hu, n.value[0]);
  for (const auto& n : edit.transferFunction().colorNodes())
    tf.addColor(n.hu, {n.value[0], n.value[1], n.value[2]});
  TempDir dir;
  const fs::path file = dir.file("mine.json");
  TransferFunctionFile::save(file, tf, "edited");
  const TransferFunction back = TransferFunctionFile::load(file);
  expectIdentical(tf, back);
  EXPECT_EQ(back.lookupTable(512, -1024, 3071), tf.lookupTable(512, -1024, 3071));
  // Saved again over the first: no temporary left beside it, and the same bytes.
  TransferFunctionFile::save(file, back, "edited");
  std::size_t entries = 0;
  for (const auto& e : fs::directory_iterator(dir.path())) entries += e.is_regular_file();
  EXPECT_EQ(entries, 1u);
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), tf.toJson("edited"));
  // The preset library reads it like a shipped preset.
  fs::create_directories(dir.path() / "lib" / "transfer-functions");
  fs::copy_file(file, dir.path() / "lib" / "transfer-functions" / "mine.json");
  expectIdentical(PresetLibrary({dir.path() / "lib"}).transferFunction("mine"), tf);
}

TEST(TransferFunctionFile, AShippedPresetLoadsStrictly) {
  for (const std::string& name : PresetLibrary::standard().transferFunctionNames())
    expectIdentical(
        TransferFunctionFile::load(PresetLibrary::standard().fileOf("transfer-functions", name)),
        PresetLibrary::standard().transferFunction(name));
}

std::string refusal(const std::string& text, const fs::path& file) {
  try {
    TransferFunctionFile::parse(text, file);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "accepted";
}

TEST(TransferFunctionFile, MalformedFilesAreRefusedWithTheReason) {
  const std::string color = R"("color": [{"hu": 0, "rgb": [1, 1, 1]}])";
  const std::string opacity = R"("opacity": [{"hu": 0, "opacity": 0.5}])";
  const std::vector<std::pair<std::string, std::string>> cases{
      {R"({"opacity": [)", "not JSON"},
      {"[1, 2]", "not a JSON object"},
      {"{" + color + "}", "missing \"opacity\""},
      {"{" + opacity + "}", "missing \"color\""},
      {R"({"opacity": [], )" + color + "}", "non-empty list"},
      {R"({"opacity": {"hu": 0}, )" + color + "}", "non-empty list"},
      {R"({"opacity": [{"opacity": 0.5}], )" + color + "}", "opacity[0]: missing \"hu\""},
      {R"({"opacity": [{"hu": "low", "opacity": 0.5}], )" + color + "}",
       "\"hu\" must be a number, got string"},
      {R"({"opacity": [{"hu": 0, "opacity": true}], )" + color + "}",
       "\"opacity\" must be a number, got boolean"},
      {R"({"opacity": [{"hu": 0, "opacity": 0}, {"hu": 100, "opacity": 1.5}], )" + color + "}",
       "opacity[1] opacity is 1.5, outside 0..1"},
      {R"({"opacity": [{"hu": 0, "opacity": -0.1}], )" + color + "}", "outside 0..1"},
      {R"({"opacity": [{"hu": 100, "opacity": 0}, {"hu": 50, "opacity": 0.2}], )" + color + "}",
       "opacity[1]: HU 50 is not above the previous node's 100"},
      {R"({"opacity": [{"hu": 100, "opacity": 0}, {"hu": 100, "opacity": 0.2}], )" + color + "}",
       "HU must increase"},
      {"{" + opacity + R"(, "color": [{"hu": 0, "rgb": [1, 1]}]})", "color[0]: \"rgb\" must be"},
      {"{" + opacity + R"(, "color": [{"hu": 0, "rgb": [1, "x", 1]}]})",
       "color[0] rgb[1] must be a number"},
      {"{" + opacity + R"(, "color": [{"hu": 0, "rgb": [1, 1, 2]}]})",
       "color[0] rgb[2] is 2, outside 0..1"},
      {"{" + opacity + R"(, "color": [{"hu": 0}]})", "color[0]: missing \"rgb\""},
      {"{" + opacity + R"(, "color": [{"hu": 0, "rgb": [1, 1, 1]}, {"hu": -5, "rgb": [0, 0, 0]}]})",
       "color[1]: HU -5 is not above"},
      {R"({"unit_distance_mm": 0, )" + opacity + ", " + color + "}", "must be positive"},
      {R"({"unit_distance_mm": "1", )" + opacity + ", " + color + "}", "must be a number"},
      // JSON has no NaN: the literal is not JSON; a number too large for a double overflows.
      {R"({"opacity": [{"hu": NaN, "opacity": 0.5}], )" + color + "}", "not JSON"},
      {R"({"opacity": [{"hu": 1e999, "opacity": 0.5}], )" + color + "}", "number overflow"},
  };
  const fs::path file = "/some/where/bad.json";
  for (const auto& [text, reason] : cases) {
    const std::string message = refusal(text, file);
    EXPECT_NE(message.find("transfer function file /some/where/bad.json: "), std::string::npos)
        << text << " -> " << message;
    EXPECT_NE(message.find(reason), std::string::npos) << text << " -> " << message;
  }
}

TEST(TransferFunctionFile, MissingFilesAndUnwritableFoldersAreNamed) {
  TempDir dir;
  try {
    TransferFunctionFile::load(dir.file("absent.json"));
    FAIL() << "accepted a missing file";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("absent.json: cannot be read"), std::string::npos);
  }
  TransferFunction tf;
  tf.addOpacity(0, 0.1);
  tf.addColor(0, {1, 0, 0});
  try {
    TransferFunctionFile::save(dir.path() / "no" / "such" / "folder" / "x.json", tf);
    FAIL() << "wrote into a missing folder";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("x.json"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace cardio
