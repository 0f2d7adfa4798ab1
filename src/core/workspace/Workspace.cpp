#include "core/workspace/Workspace.h"

#include <cmath>
#include <nlohmann/json.hpp>
#include <set>

#include "core/mpr/SlabMode.h"

namespace cardio {
namespace {

using Json = nlohmann::ordered_json;
constexpr const char* kFormat = "cardio4d-workspace";

std::string join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}
std::string item(const std::string& path, std::size_t i) {
  return path + "[" + std::to_string(i) + "]";
}

// ---- reading: every accessor names the field it looks at ----

const Json& field(const Json& object, const std::string& path, const std::string& key) {
  if (!object.is_object()) throw WorkspaceFieldError(path, "is not an object");
  const auto it = object.find(key);
  if (it == object.end()) throw WorkspaceFieldError(join(path, key), "is missing");
  return *it;
}

std::string typeProblem(const Json& v, const char* expected) {
  if (v.is_null() && std::string(expected) == "a number")
    return "is null, expected a number (NaN and infinity cannot be stored)";
  return std::string("is ") + v.type_name() + ", expected " + expected;
}

double number(const Json& v, const std::string& path) {
  if (!v.is_number()) throw WorkspaceFieldError(path, typeProblem(v, "a number"));
  return v.get<double>();
}

std::string text(const Json& v, const std::string& path) {
  if (!v.is_string()) throw WorkspaceFieldError(path, typeProblem(v, "a string"));
  return v.get<std::string>();
}

bool boolean(const Json& v, const std::string& path) {
  if (!v.is_boolean()) throw WorkspaceFieldError(path, typeProblem(v, "true or false"));
  return v.get<bool>();
}

long long integer(const Json& v, const std::string& path, long long lo) {
  if (!v.is_number_integer()) throw WorkspaceFieldError(path, typeProblem(v, "a whole number"));
  const long long n = v.get<long long>();
  if (n < lo)
    throw WorkspaceFieldError(path, "is " + std::to_string(n) + ", below " + std::to_string(lo));
  return n;
}

const Json& array(const Json& v, const std::string& path, std::size_t size = 0) {
  if (!v.is_array()) throw WorkspaceFieldError(path, typeProblem(v, "a list"));
  if (size && v.size() != size)
    throw WorkspaceFieldError(
        path, "has " + std::to_string(v.size()) + " entries, expected " + std::to_string(size));
  return v;
}

Vec3 vec3(const Json& v, const std::string& path) {
  array(v, path, 3);
  return {number(v[0], item(path, 0)), number(v[1], item(path, 1)), number(v[2], item(path, 2))};
}

WorkspaceViewState readView(const Json& j, const std::string& path) {
  WorkspaceViewState v;
  v.name = text(field(j, path, "name"), join(path, "name"));
  v.slabMm = number(field(j, path, "slab_mm"), join(path, "slab_mm"));
  v.mode = text(field(j, path, "mode"), join(path, "mode"));
  v.zoom = number(field(j, path, "zoom"), join(path, "zoom"));
  return v;
}

void readLayout(const Json& j, Workspace& ws) {
  const std::string p = "layout";
  ws.layout = text(field(j, p, "layout"), join(p, "layout"));
  ws.maximised = text(field(j, p, "maximised"), join(p, "maximised"));
  ws.crosshair = vec3(field(j, p, "crosshair"), join(p, "crosshair"));
  const Json& r = array(field(j, p, "rotation"), join(p, "rotation"), 9);
  for (std::size_t i = 0; i < 9; ++i) ws.rotation[i] = number(r[i], item(join(p, "rotation"), i));
  ws.window = number(field(j, p, "window"), join(p, "window"));
  ws.level = number(field(j, p, "level"), join(p, "level"));
  const Json& views = array(field(j, p, "views"), join(p, "views"));
  for (std::size_t i = 0; i < views.size(); ++i)
    ws.views.push_back(readView(views[i], item(join(p, "views"), i)));
}

WorkspaceCamera readCamera(const Json& j) {
  const std::string p = "camera";
  WorkspaceCamera c;
  c.position = vec3(field(j, p, "position"), join(p, "position"));
  c.focalPoint = vec3(field(j, p, "focal_point"), join(p, "focal_point"));
  c.viewUp = vec3(field(j, p, "view_up"), join(p, "view_up"));
  c.viewAngle = number(field(j, p, "view_angle"), join(p, "view_angle"));
  return c;
}

void readCine(const Json& j, Workspace& ws) {
  const std::string p = "cine";
  ws.phase = static_cast<std::size_t>(integer(field(j, p, "phase"), join(p, "phase"), 0));
  ws.cardiacTime = number(field(j, p, "cardiac_time"), join(p, "cardiac_time"));
  ws.playing = boolean(field(j, p, "playing"), join(p, "playing"));
}

Measurement readMeasurement(const Json& j, const std::string& path) {
  Measurement m;
  m.id = static_cast<int>(integer(field(j, path, "id"), join(path, "id"), 1));
  try {
    m.kind = parseMeasurementKind(text(field(j, path, "kind"), join(path, "kind")));
  } catch (const WorkspaceFieldError&) {
    throw;
  } catch (const std::invalid_argument& e) {
    throw WorkspaceFieldError(join(path, "kind"), e.what());
  }
  const std::string pp = join(path, "points");
  const Json& points = array(field(j, path, "points"), pp);
  for (std::size_t i = 0; i < points.size(); ++i) m.points.push_back(vec3(points[i], item(pp, i)));
  m.text = text(field(j, path, "text"), join(path, "text"));
  const Json& phase = field(j, path, "phase");
  if (!(phase.is_string() && phase.get<std::string>() == "all"))
    m.phase = static_cast<std::size_t>(integer(phase, join(path, "phase"), 0));
  m.view = text(field(j, path, "view"), join(path, "view"));
  return m;
}

void readMeasurements(const Json& j, Workspace& ws) {
  const std::string p = "measurements";
  ws.nextMeasurementId = static_cast<int>(integer(field(j, p, "next_id"), join(p, "next_id"), 1));
  const Json& items = array(field(j, p, "items"), join(p, "items"));
  for (std::size_t i = 0; i < items.size(); ++i)
    ws.measurements.push_back(readMeasurement(items[i], item(join(p, "items"), i)));
}

// ---- writing ----

Json vec3Json(const Vec3& v) { return Json::array({v[0], v[1], v[2]}); }

Json layoutJson(const Workspace& ws) {
  Json views = Json::array();
  for (const WorkspaceViewState& v : ws.views)
    views.push_back({{"name", v.name}, {"slab_mm", v.slabMm}, {"mode", v.mode}, {"zoom", v.zoom}});
  Json rotation = Json::array();
  for (double r : ws.rotation) rotation.push_back(r);
  return {
      {"layout", ws.layout},  {"maximised", ws.maximised}, {"crosshair", vec3Json(ws.crosshair)},
      {"rotation", rotation}, {"window", ws.window},       {"level", ws.level},
      {"views", views}};
}

Json measurementJson(const Measurement& m) {
  Json points = Json::array();
  for (const Vec3& p : m.points) points.push_back(vec3Json(p));
  return {{"id", m.id},
          {"kind", measurementKindName(m.kind)},
          {"points", points},
          {"text", m.text},
          {"phase", m.phase ? Json(*m.phase) : Json("all")},
          {"view", m.view}};
}

// ---- validation ----

void finite(double v, const std::string& path) {
  if (!std::isfinite(v)) throw WorkspaceFieldError(path, "is not a finite number");
}
void finite(const Vec3& v, const std::string& path) {
  for (std::size_t i = 0; i < 3; ++i) finite(v[i], item(path, i));
}

void validateView(const WorkspaceViewState& v, const std::string& path) {
  if (v.name.empty()) throw WorkspaceFieldError(join(path, "name"), "is empty");
  finite(v.slabMm, join(path, "slab_mm"));
  if (v.slabMm < 0) throw WorkspaceFieldError(join(path, "slab_mm"), "is negative");
  try {
    parseSlabMode(v.mode);
  } catch (const std::invalid_argument& e) {
    throw WorkspaceFieldError(join(path, "mode"), e.what());
  }
  finite(v.zoom, join(path, "zoom"));
  if (v.zoom <= 0) throw WorkspaceFieldError(join(path, "zoom"), "is not positive");
}

void validateRotation(const std::array<double, 9>& r) {
  for (std::size_t i = 0; i < 9; ++i) finite(r[i], item("layout.rotation", i));
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      const double d =
          r[3 * a] * r[3 * b] + r[3 * a + 1] * r[3 * b + 1] + r[3 * a + 2] * r[3 * b + 2];
      if (std::abs(d - (a == b ? 1.0 : 0.0)) > 1e-6)
        throw WorkspaceFieldError("layout.rotation", "is not a rotation (rows not orthonormal)");
    }
}

void validateLayout(const Workspace& ws) {
  static const std::set<std::string> layouts{"2x2", "1x3", "single"};
  if (!layouts.count(ws.layout))
    throw WorkspaceFieldError("layout.layout", "is \"" + ws.layout + "\", not 2x2, 1x3 or single");
  static const std::set<std::string> views{"", "axial", "coronal", "sagittal", "oblique", "3d"};
  if (!views.count(ws.maximised))
    throw WorkspaceFieldError("layout.maximised", "is \"" + ws.maximised +
                                                      "\", not a view (axial, coronal, sagittal, "
                                                      "oblique, 3d) or empty");
  finite(ws.crosshair, "layout.crosshair");
  validateRotation(ws.rotation);
  finite(ws.window, "layout.window");
  if (ws.window <= 0) throw WorkspaceFieldError("layout.window", "is not positive");
  finite(ws.level, "layout.level");
  for (std::size_t i = 0; i < ws.views.size(); ++i)
    validateView(ws.views[i], item("layout.views", i));
}

void validateMeasurements(const Workspace& ws) {
  std::set<int> ids;
  for (std::size_t i = 0; i < ws.measurements.size(); ++i) {
    const Measurement& m = ws.measurements[i];
    const std::string path = item("measurements.items", i);
    try {
      validateMeasurement(m);
    } catch (const std::invalid_argument& e) {
      throw WorkspaceFieldError(path, e.what());
    }
    if (m.id < 1) throw WorkspaceFieldError(join(path, "id"), "is not positive");
    if (!ids.insert(m.id).second)
      throw WorkspaceFieldError(join(path, "id"), std::to_string(m.id) + " appears twice");
    if (m.id >= ws.nextMeasurementId)
      throw WorkspaceFieldError("measurements.next_id",
                                "is not above measurement id " + std::to_string(m.id));
  }
}

}  // namespace

WorkspaceFieldError::WorkspaceFieldError(const std::string& field, const std::string& problem)
    : std::invalid_argument(field.empty() ? problem : "field \"" + field + "\" " + problem),
      field(field) {}

bool WorkspaceViewState::operator==(const WorkspaceViewState& o) const {
  return name == o.name && slabMm == o.slabMm && mode == o.mode && zoom == o.zoom;
}

bool WorkspaceCamera::operator==(const WorkspaceCamera& o) const {
  return position == o.position && focalPoint == o.focalPoint && viewUp == o.viewUp &&
         viewAngle == o.viewAngle;
}

void Workspace::validate() const {
  validateLayout(*this);
  if (camera) {
    finite(camera->position, "camera.position");
    finite(camera->focalPoint, "camera.focal_point");
    finite(camera->viewUp, "camera.view_up");
    finite(camera->viewAngle, "camera.view_angle");
    if (!(camera->viewAngle > 0 && camera->viewAngle < 180))
      throw WorkspaceFieldError("camera.view_angle", "is outside (0, 180) degrees");
  }
  finite(cardiacTime, "cine.cardiac_time");
  if (cardiacTime < 0 || cardiacTime >= 1)
    throw WorkspaceFieldError("cine.cardiac_time", "is outside [0, 1)");
  if (nextMeasurementId < 1) throw WorkspaceFieldError("measurements.next_id", "is not positive");
  validateMeasurements(*this);
}

std::string Workspace::toJson() const {
  validate();
  Json items = Json::array();
  for (const Measurement& m : measurements) items.push_back(measurementJson(m));
  Json j{{"format", kFormat},
         {"version", kFormatVersion},
         {"study", study},
         {"identity", identity ? identity->toJson() : Json()},
         {"layout", layoutJson(*this)}};
  j["transfer_function"] = transferFunction ? Json::parse(transferFunction->toJson()) : Json();
  j["camera"] = camera ? Json{{"position", vec3Json(camera->position)},
                              {"focal_point", vec3Json(camera->focalPoint)},
                              {"view_up", vec3Json(camera->viewUp)},
                              {"view_angle", camera->viewAngle}}
                       : Json();
  j["cine"] = {{"phase", phase}, {"cardiac_time", cardiacTime}, {"playing", playing}};
  j["measurements"] = {{"next_id", nextMeasurementId}, {"items", items}};
  // nlohmann writes a double as the shortest text that reads back to it exactly.
  return j.dump(2) + "\n";
}

Workspace Workspace::fromJson(const std::string& textIn) {
  Json j;
  try {
    j = Json::parse(textIn);
  } catch (const nlohmann::json::exception& e) {
    throw WorkspaceFieldError("", std::string("not JSON (") + e.what() + ")");
  }
  if (!j.is_object()) throw WorkspaceFieldError("", "is not a JSON object");
  if (!j.contains("format") || j["format"] != kFormat)
    throw WorkspaceFieldError("format", std::string("is not \"") + kFormat + "\"");
  const long long version = integer(field(j, "", "version"), "version", 0);
  if (version != 1 && version != kFormatVersion)
    throw WorkspaceFieldError("version", "is " + std::to_string(version) +
                                             "; this build reads versions 1 to " +
                                             std::to_string(kFormatVersion));
  Workspace ws;
  ws.study = text(field(j, "", "study"), "study");
  const auto identity = j.find("identity");
  if (version >= 2 && identity != j.end() && !identity->is_null()) {
    try {
      ws.identity = StudyIdentity::fromJson(*identity);
    } catch (const IdentityFieldError& e) {
      throw WorkspaceFieldError(e.field.empty() ? "identity" : "identity." + e.field, e.problem);
    }
  }
  readLayout(field(j, "", "layout"), ws);
  const auto tf = j.find("transfer_function");
  if (tf != j.end() && !tf->is_null()) {
    try {
      ws.transferFunction = TransferFunction::fromJson(tf->dump());
    } catch (const std::invalid_argument& e) {
      throw WorkspaceFieldError("transfer_function", e.what());
    }
  }
  const auto camera = j.find("camera");
  if (camera != j.end() && !camera->is_null()) ws.camera = readCamera(*camera);
  readCine(field(j, "", "cine"), ws);
  readMeasurements(field(j, "", "measurements"), ws);
  ws.validate();
  return ws;
}

std::string Workspace::mismatch(const StudyIdentity& current) const {
  if (!identity)
    return "it was saved without a study identity (workspace version 1, by an older cardio4d), "
           "so it cannot be verified to be this study's";
  if (const auto d = current.differenceFrom(*identity))
    return "it belongs to another study: " + d->describe();
  return "";
}

bool Workspace::operator==(const Workspace& o) const {
  return study == o.study && identity == o.identity && layout == o.layout &&
         maximised == o.maximised && crosshair == o.crosshair && rotation == o.rotation &&
         window == o.window && level == o.level && views == o.views &&
         transferFunction == o.transferFunction && camera == o.camera && phase == o.phase &&
         cardiacTime == o.cardiacTime && playing == o.playing && measurements == o.measurements &&
         nextMeasurementId == o.nextMeasurementId;
}

}  // namespace cardio
