#include "core/TransferFunction.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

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

std::vector<std::string> TransferFunction::presetNames() {
  return {"cardiac", "bone", "soft-tissue", "vessels"};
}

TransferFunction TransferFunction::preset(const std::string& name) {
  TransferFunction tf;
  if (name == "cardiac") {
    // Contrast-filled chambers and coronaries bright, myocardium faint, fat and lung clear.
    tf.addOpacity(-1024, 0.0);
    tf.addOpacity(60, 0.0);
    tf.addOpacity(110, 0.02);
    tf.addOpacity(220, 0.04);
    tf.addOpacity(300, 0.35);
    tf.addOpacity(500, 0.6);
    tf.addOpacity(3071, 0.8);
    tf.addColor(-1024, {0.0, 0.0, 0.0});
    tf.addColor(80, {0.55, 0.15, 0.1});
    tf.addColor(250, {0.85, 0.3, 0.2});
    tf.addColor(450, {1.0, 0.85, 0.7});
    tf.addColor(1000, {1.0, 1.0, 0.95});
    tf.addColor(3071, {1.0, 1.0, 1.0});
  } else if (name == "bone") {
    tf.addOpacity(-1024, 0.0);
    tf.addOpacity(250, 0.0);
    tf.addOpacity(600, 0.5);
    tf.addOpacity(3071, 0.9);
    tf.addColor(-1024, {0.0, 0.0, 0.0});
    tf.addColor(250, {0.75, 0.65, 0.5});
    tf.addColor(800, {1.0, 0.97, 0.9});
    tf.addColor(3071, {1.0, 1.0, 1.0});
  } else if (name == "soft-tissue") {
    tf.addOpacity(-1024, 0.0);
    tf.addOpacity(-150, 0.0);
    tf.addOpacity(-50, 0.01);
    tf.addOpacity(40, 0.03);
    tf.addOpacity(200, 0.08);
    tf.addOpacity(3071, 0.3);
    tf.addColor(-1024, {0.0, 0.0, 0.0});
    tf.addColor(-100, {0.9, 0.8, 0.5});
    tf.addColor(40, {0.8, 0.4, 0.35});
    tf.addColor(300, {1.0, 0.9, 0.85});
    tf.addColor(3071, {1.0, 1.0, 1.0});
  } else if (name == "vessels") {
    tf.addOpacity(-1024, 0.0);
    tf.addOpacity(200, 0.0);
    tf.addOpacity(300, 0.5);
    tf.addOpacity(600, 0.7);
    tf.addOpacity(900, 0.0);
    tf.addOpacity(3071, 0.0);
    tf.addColor(-1024, {0.0, 0.0, 0.0});
    tf.addColor(200, {0.8, 0.1, 0.1});
    tf.addColor(450, {1.0, 0.6, 0.5});
    tf.addColor(3071, {1.0, 1.0, 1.0});
  } else {
    throw std::invalid_argument("unknown transfer function preset '" + name +
                                "' (known: cardiac, bone, soft-tissue, vessels)");
  }
  return tf;
}

}  // namespace cardio
