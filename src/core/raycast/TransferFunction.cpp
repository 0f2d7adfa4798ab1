#include "core/raycast/TransferFunction.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

namespace cardio {

namespace {
// A node at opacity 1 would have infinite extinction; cap it where one unit already stops light.
constexpr double kMaxOpacity = 1.0 - 1e-6;
}  // namespace

TransferFunction::TransferFunction(double unitDistanceMm) : unitDistanceMm_(unitDistanceMm) {
  if (!(unitDistanceMm > 0) || !std::isfinite(unitDistanceMm))
    throw std::invalid_argument("transfer function unit distance must be positive");
}

void TransferFunction::insert(std::vector<Node>& nodes, const Node& node) {
  if (!std::isfinite(node.hu)) throw std::invalid_argument("transfer function node HU not finite");
  auto it = std::lower_bound(nodes.begin(), nodes.end(), node.hu,
                             [](const Node& n, double hu) { return n.hu < hu; });
  if (it != nodes.end() && it->hu == node.hu)
    *it = node;
  else
    nodes.insert(it, node);
}

void TransferFunction::addColor(double hu, const Rgb& rgb) {
  for (double c : rgb)
    if (!(c >= 0 && c <= 1)) throw std::invalid_argument("colour components must be in [0, 1]");
  insert(color_, {hu, rgb});
  ++revision_;
}

void TransferFunction::addOpacity(double hu, double opacityPerUnit) {
  if (!(opacityPerUnit >= 0 && opacityPerUnit <= 1))
    throw std::invalid_argument("opacity must be in [0, 1]");
  insert(opacity_, {hu, {std::min(opacityPerUnit, kMaxOpacity), 0, 0}});
  ++revision_;
}

namespace {
void eraseAt(std::vector<TransferFunction::Node>& nodes, std::size_t index, const char* what) {
  if (index >= nodes.size())
    throw std::out_of_range(std::string(what) + " node " + std::to_string(index) + " of " +
                            std::to_string(nodes.size()));
  nodes.erase(nodes.begin() + static_cast<std::ptrdiff_t>(index));
}
}  // namespace

void TransferFunction::removeColor(std::size_t index) {
  eraseAt(color_, index, "colour");
  ++revision_;
}

void TransferFunction::removeOpacity(std::size_t index) {
  eraseAt(opacity_, index, "opacity");
  ++revision_;
}

void TransferFunction::clear() {
  color_.clear();
  opacity_.clear();
  ++revision_;
}

std::array<double, 3> TransferFunction::evaluate(const std::vector<Node>& nodes, double hu) {
  if (nodes.empty()) return {0, 0, 0};
  if (hu <= nodes.front().hu) return nodes.front().value;
  if (hu >= nodes.back().hu) return nodes.back().value;
  auto hi = std::upper_bound(nodes.begin(), nodes.end(), hu,
                             [](double h, const Node& n) { return h < n.hu; });
  auto lo = hi - 1;
  const double t = (hu - lo->hu) / (hi->hu - lo->hu);
  std::array<double, 3> out;
  for (int c = 0; c < 3; ++c) out[c] = lo->value[c] + t * (hi->value[c] - lo->value[c]);
  return out;
}

Rgb TransferFunction::color(double hu) const { return evaluate(color_, hu); }
double TransferFunction::opacity(double hu) const { return evaluate(opacity_, hu)[0]; }

double TransferFunction::extinction(double hu) const {
  return -std::log1p(-opacity(hu)) / unitDistanceMm_;
}

double TransferFunction::maxOpacity(double huLo, double huHi) const {
  // Piecewise linear: the maximum lies at an end of the interval or at a node inside it.
  double m = std::max(opacity(huLo), opacity(huHi));
  for (const Node& n : opacity_)
    if (n.hu > huLo && n.hu < huHi) m = std::max(m, n.value[0]);
  return m;
}

std::vector<float> TransferFunction::lookupTable(int size, double huMin, double huMax) const {
  if (size < 2 || !(huMax > huMin)) throw std::invalid_argument("bad lookup table range");
  std::vector<float> rgba(4 * static_cast<std::size_t>(size));
  for (int i = 0; i < size; ++i) {
    const double hu = huMin + (huMax - huMin) * i / (size - 1);
    const Rgb c = color(hu);
    for (int ch = 0; ch < 3; ++ch) rgba[4 * i + ch] = static_cast<float>(c[ch]);
    rgba[4 * i + 3] = static_cast<float>(extinction(hu));
  }
  return rgba;
}

TransferFunction TransferFunction::fromJson(const std::string& text) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(std::string("not JSON (") + e.what() + ")");
  }
  try {
    if (!j.is_object()) throw std::invalid_argument("not a JSON object");
    TransferFunction tf(j.value("unit_distance_mm", 1.0));
    const auto& opacity = j.at("opacity");
    const auto& color = j.at("color");
    if (!opacity.is_array() || opacity.empty() || !color.is_array() || color.empty())
      throw std::invalid_argument("\"opacity\" and \"color\" must be non-empty lists of nodes");
    for (const auto& n : opacity)
      tf.addOpacity(n.at("hu").get<double>(), n.at("opacity").get<double>());
    for (const auto& n : color) {
      const auto rgb = n.at("rgb").get<std::vector<double>>();
      if (rgb.size() != 3) throw std::invalid_argument("\"rgb\" must hold 3 numbers");
      tf.addColor(n.at("hu").get<double>(), {rgb[0], rgb[1], rgb[2]});
    }
    return tf;
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(std::string("not a transfer function (") + e.what() + ")");
  }
}

std::string TransferFunction::toJson(const std::string& description) const {
  nlohmann::ordered_json j;
  if (!description.empty()) j["description"] = description;
  j["unit_distance_mm"] = unitDistanceMm_;
  j["opacity"] = nlohmann::ordered_json::array();
  for (const Node& n : opacity_) j["opacity"].push_back({{"hu", n.hu}, {"opacity", n.value[0]}});
  j["color"] = nlohmann::ordered_json::array();
  for (const Node& n : color_)
    j["color"].push_back({{"hu", n.hu}, {"rgb", {n.value[0], n.value[1], n.value[2]}}});
  return j.dump(2) + "\n";
}

}  // namespace cardio
