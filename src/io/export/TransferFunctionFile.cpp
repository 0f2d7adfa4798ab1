#include "io/export/TransferFunctionFile.h"

#include <unistd.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

namespace cardio {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

double finiteNumber(const json& node, const std::string& key, const std::string& where) {
  if (!node.contains(key)) throw std::invalid_argument(where + ": missing \"" + key + "\"");
  const json& v = node[key];
  if (!v.is_number())
    throw std::invalid_argument(where + ": \"" + key + "\" must be a number, got " +
                                std::string(v.type_name()));
  const double d = v.get<double>();
  if (!std::isfinite(d)) throw std::invalid_argument(where + ": \"" + key + "\" is not finite");
  return d;
}

double unitInterval(double v, const std::string& what) {
  if (!(v >= 0 && v <= 1))
    throw std::invalid_argument(what + " is " + number(v) + ", outside 0..1");
  return v;
}

const json& nodeList(const json& j, const char* key) {
  if (!j.contains(key)) throw std::invalid_argument(std::string("missing \"") + key + "\"");
  const json& list = j[key];
  if (!list.is_array() || list.empty())
    throw std::invalid_argument(std::string("\"") + key + "\" must be a non-empty list of nodes");
  return list;
}

// The nodes' HU, checked strictly increasing (a file that repeats or reorders them is
// ambiguous: which node wins is not the user's choice).
double huOf(const json& node, const std::string& where, double previous) {
  if (!node.is_object()) throw std::invalid_argument(where + ": must be an object");
  const double hu = finiteNumber(node, "hu", where);
  if (!(hu > previous))
    throw std::invalid_argument(where + ": HU " + number(hu) +
                                " is not above the previous node's " + number(previous) +
                                " (HU must increase)");
  return hu;
}

TransferFunction fromDocument(const json& j) {
  if (!j.is_object()) throw std::invalid_argument("not a JSON object");
  double unit = 1.0;
  if (j.contains("unit_distance_mm")) {
    unit = finiteNumber(j, "unit_distance_mm", "top level");
    if (!(unit > 0)) throw std::invalid_argument("\"unit_distance_mm\" must be positive");
  }
  TransferFunction tf(unit);
  double previous = -std::numeric_limits<double>::infinity();
  const json& opacity = nodeList(j, "opacity");
  for (std::size_t i = 0; i < opacity.size(); ++i) {
    const std::string where = "opacity[" + std::to_string(i) + "]";
    previous = huOf(opacity[i], where, previous);
    tf.addOpacity(previous,
                  unitInterval(finiteNumber(opacity[i], "opacity", where), where + " opacity"));
  }
  previous = -std::numeric_limits<double>::infinity();
  const json& color = nodeList(j, "color");
  for (std::size_t i = 0; i < color.size(); ++i) {
    const std::string where = "color[" + std::to_string(i) + "]";
    previous = huOf(color[i], where, previous);
    if (!color[i].contains("rgb")) throw std::invalid_argument(where + ": missing \"rgb\"");
    const json& rgb = color[i]["rgb"];
    if (!rgb.is_array() || rgb.size() != 3)
      throw std::invalid_argument(where + ": \"rgb\" must be a list of 3 numbers");
    Rgb c{};
    for (int ch = 0; ch < 3; ++ch) {
      const std::string what = where + " rgb[" + std::to_string(ch) + "]";
      if (!rgb[ch].is_number())
        throw std::invalid_argument(what + " must be a number, got " +
                                    std::string(rgb[ch].type_name()));
      c[ch] = rgb[ch].get<double>();
      if (!std::isfinite(c[ch])) throw std::invalid_argument(what + " is not finite");
      unitInterval(c[ch], what);
    }
    tf.addColor(previous, c);
  }
  return tf;
}

}  // namespace

TransferFunction TransferFunctionFile::parse(const std::string& text, const fs::path& file) {
  const std::string prefix = "transfer function file " + file.string() + ": ";
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    throw std::invalid_argument(prefix + "not JSON (" + e.what() + ")");
  }
  try {
    return fromDocument(j);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(prefix + e.what());
  }
}

TransferFunction TransferFunctionFile::load(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in)
    throw std::invalid_argument("transfer function file " + file.string() + ": cannot be read");
  std::ostringstream text;
  text << in.rdbuf();
  return parse(text.str(), file);
}

void TransferFunctionFile::save(const fs::path& file, const TransferFunction& tf,
                                const std::string& description) {
  const fs::path temporary =
      file.string() + ".tmp-" + std::to_string(static_cast<long>(::getpid()));
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << tf.toJson(description);
    out.flush();
    if (!out) {
      std::error_code ec;
      fs::remove(temporary, ec);
      throw std::runtime_error("cannot write the transfer function file " + file.string());
    }
  }
  std::error_code ec;
  fs::rename(temporary, file, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    throw std::runtime_error("cannot write the transfer function file " + file.string() + " (" +
                             ec.message() + ")");
  }
}

}  // namespace cardio
