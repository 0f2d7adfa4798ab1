// The workspace's JSON: a bit-exact round trip of awkward doubles, and every wrong field named.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <nlohmann/json.hpp>

#include "core/workspace/Workspace.h"

namespace cardio {
namespace {

// Doubles that a fixed number of digits would not bring back: 0.1 + 0.2, 1/3, a subnormal,
// the neighbour of 1, -0.
Workspace awkward() {
  Workspace ws;
  ws.study = "/data/ct 4d/ünïcode \"quoted\"";
  StudyIdentity id;
  id.studyUid = "1.2.840.1";
  id.seriesUids = {"1.2.840.1.1", "1.2.840.1.2"};
  id.geometry = "48x48x48 voxels";
  id.geometryHash = 0xfedcba9876543210ull;
  id.contentHash = 0x0123456789abcdefull;
  ws.identity = id;
  ws.layout = "1x3";
  ws.maximised = "coronal";
  ws.crosshair = {0.1 + 0.2, 1.0 / 3, -4.9406564584124654e-324};
  const double c = std::cos(0.7), s = std::sin(0.7);
  ws.rotation = {c, -s, 0, s, c, 0, 0, 0, 1};
  ws.window = std::nextafter(600.0, 700.0);
  ws.level = -0.0;
  ws.views = {
      {"axial", 10.0 / 7, "mip", 1.7}, {"coronal", 0, "thin", 1}, {"sagittal", 5, "mean", 0.25}};
  TransferFunction tf(0.75);
  tf.addOpacity(-1024, 0);
  tf.addOpacity(150.0 / 7, 0.3);
  tf.addColor(-1024, {0, 0, 0});
  tf.addColor(300.1, {0.9, 1.0 / 3, 0.2});
  ws.transferFunction = tf;
  ws.camera = WorkspaceCamera{{123.456789012345678, -1e-17, 400}, {0, 0, 1.0 / 9}, {0, 0, 1}, 30.5};
  ws.phase = 7;
  ws.cardiacTime = 0.7 + 1e-16;
  ws.playing = false;
  Measurement d;
  d.id = 3;
  d.kind = MeasurementKind::Distance;
  d.points = {{-12.345678901234567, 3.3, 0.1}, {std::nextafter(5.0, 6.0), -7.0 / 3, 0.1}};
  d.phase = 2;
  d.view = "axial";
  Measurement p;
  p.id = 5;
  p.kind = MeasurementKind::Point;
  p.points = {{1e300, -1e-300, 2}};
  p.text = "left main\n\"ostium\"";
  ws.measurements = {d, p};
  ws.nextMeasurementId = 8;
  return ws;
}

bool bitEqual(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(Workspace, RoundTripIsBitExact) {
  const Workspace ws = awkward();
  const Workspace back = Workspace::fromJson(ws.toJson());
  EXPECT_EQ(back, ws);
  // == treats -0 and 0 as equal; the bits must match too.
  EXPECT_TRUE(bitEqual(back.level, -0.0));
  EXPECT_TRUE(bitEqual(back.crosshair[2], ws.crosshair[2]));
  for (std::size_t i = 0; i < ws.measurements.size(); ++i)
    for (std::size_t k = 0; k < ws.measurements[i].points.size(); ++k)
      for (int c = 0; c < 3; ++c)
        EXPECT_TRUE(bitEqual(back.measurements[i].points[k][c], ws.measurements[i].points[k][c]));
  EXPECT_EQ(back.toJson(), ws.toJson());  // and the text is stable
  // Defaults round-trip too (no transfer function, no camera).
  EXPECT_EQ(Workspace::fromJson(Workspace().toJson()), Workspace());
}

// Edits the saved JSON, loads it, and expects a refusal naming `field`.
template <typename Edit>
void expectRefused(Edit edit, const std::string& field, const std::string& words = "") {
  nlohmann::ordered_json j = nlohmann::ordered_json::parse(awkward().toJson());
  edit(j);
  try {
    Workspace::fromJson(j.dump());
    FAIL() << "accepted a workspace with a wrong " << field;
  } catch (const WorkspaceFieldError& e) {
    EXPECT_EQ(e.field, field) << e.what();
    if (!field.empty()) {
      EXPECT_NE(std::string(e.what()).find("\"" + field + "\""), std::string::npos) << e.what();
    }
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

TEST(Workspace, WrongFieldsAreNamed) {
  using J = nlohmann::ordered_json;
  expectRefused([](J& j) { j["layout"]["window"] = "wide"; }, "layout.window",
                "is string, expected a number");
  expectRefused([](J& j) { j["layout"]["crosshair"][1] = nullptr; }, "layout.crosshair[1]", "null");
  expectRefused([](J& j) { j["layout"]["crosshair"].erase(2); }, "layout.crosshair",
                "has 2 entries, expected 3");
  expectRefused([](J& j) { j["layout"]["layout"] = "3x3"; }, "layout.layout", "3x3");
  expectRefused([](J& j) { j["layout"]["views"][2]["mode"] = "avg"; }, "layout.views[2].mode",
                "avg");
  expectRefused([](J& j) { j["layout"]["views"][0]["zoom"] = 0; }, "layout.views[0].zoom",
                "not positive");
  expectRefused([](J& j) { j["layout"]["rotation"][0] = 2; }, "layout.rotation", "not a rotation");
  expectRefused([](J& j) { j["layout"].erase("level"); }, "layout.level", "is missing");
  expectRefused([](J& j) { j["cine"]["cardiac_time"] = 1.0; }, "cine.cardiac_time", "[0, 1)");
  expectRefused([](J& j) { j["cine"]["phase"] = -1; }, "cine.phase", "below 0");
  expectRefused([](J& j) { j["cine"]["playing"] = 1; }, "cine.playing", "expected true or false");
  expectRefused([](J& j) { j["camera"]["view_up"] = "z"; }, "camera.view_up", "expected a list");
  expectRefused([](J& j) { j["transfer_function"]["opacity"] = J::array(); }, "transfer_function",
                "non-empty");
  expectRefused([](J& j) { j["measurements"]["items"][1]["points"][0][0] = "1"; },
                "measurements.items[1].points[0][0]");
  expectRefused([](J& j) { j["measurements"]["items"][0]["kind"] = "ruler"; },
                "measurements.items[0].kind", "ruler");
  expectRefused([](J& j) { j["measurements"]["items"][0]["points"].erase(1); },
                "measurements.items[0]", "needs 2 points, has 1");
  expectRefused([](J& j) { j["measurements"]["items"][1]["id"] = 3; }, "measurements.items[1].id",
                "appears twice");
  expectRefused([](J& j) { j["measurements"]["next_id"] = 5; }, "measurements.next_id");
  expectRefused([](J& j) { j["version"] = 3; }, "version", "this build reads versions 1 to 2");
  expectRefused([](J& j) { j["identity"]["content_hash"] = "0123"; }, "identity.content_hash",
                "not 16 lower-case hex digits");
  expectRefused([](J& j) { j["identity"]["content_hash_method"] = "md5"; },
                "identity.content_hash_method", "md5");
  expectRefused([](J& j) { j["identity"].erase("geometry_hash"); }, "identity.geometry_hash",
                "is missing");
  expectRefused([](J& j) { j["identity"]["series_uids"][0] = 7; }, "identity.series_uids");
  expectRefused([](J& j) { j["format"] = "something-else"; }, "format");
  expectRefused([](J& j) { j = J::array(); }, "", "not a JSON object");
}

// A version 1 file (before identities) still loads, with no identity, and is then not taken for
// any study; a version 2 one is taken only for the study it names.
TEST(Workspace, AVersionOneFileLoadsWithoutIdentityAndMatchesNoStudy) {
  nlohmann::ordered_json j = nlohmann::ordered_json::parse(awkward().toJson());
  j["version"] = 1;
  j.erase("identity");
  const Workspace old = Workspace::fromJson(j.dump());
  EXPECT_FALSE(old.identity);
  EXPECT_EQ(old.measurements, awkward().measurements);
  const StudyIdentity id = *awkward().identity;
  EXPECT_NE(old.mismatch(id).find("cannot be verified"), std::string::npos) << old.mismatch(id);
  EXPECT_EQ(awkward().mismatch(id), "");
  StudyIdentity other = id;
  other.contentHash ^= 1;
  EXPECT_NE(awkward().mismatch(other).find("another study: the voxel content differs"),
            std::string::npos)
      << awkward().mismatch(other);
}

TEST(Workspace, TruncatedOrNonJsonTextIsRefused) {
  const std::string text = awkward().toJson();
  EXPECT_THROW(Workspace::fromJson(text.substr(0, text.size() / 2)), WorkspaceFieldError);
  EXPECT_THROW(Workspace::fromJson(""), WorkspaceFieldError);
  try {
    Workspace::fromJson(text.substr(0, 100));
  } catch (const WorkspaceFieldError& e) {
    EXPECT_NE(std::string(e.what()).find("not JSON"), std::string::npos) << e.what();
  }
}

TEST(Workspace, NothingNotFiniteIsWritten) {
  Workspace ws = awkward();
  ws.measurements[0].points[1][2] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(ws.toJson(), WorkspaceFieldError);
  ws = awkward();
  ws.camera->position[0] = std::numeric_limits<double>::infinity();
  try {
    ws.toJson();
    FAIL();
  } catch (const WorkspaceFieldError& e) {
    EXPECT_EQ(e.field, "camera.position[0]");
  }
}

}  // namespace
}  // namespace cardio
