#include "core/raycast/TransferFunctionEdit.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace cardio {

namespace {

double clamp01(double v, const char* what) {
  if (!std::isfinite(v)) throw std::invalid_argument(std::string(what) + " is not finite");
  return std::clamp(v, 0.0, 1.0);
}

Rgb clampRgb(const Rgb& rgb) {
  return {clamp01(rgb[0], "red"), clamp01(rgb[1], "green"), clamp01(rgb[2], "blue")};
}

void checkIndex(const std::vector<TransferFunction::Node>& nodes, std::size_t index,
                const char* what) {
  if (index >= nodes.size())
    throw std::out_of_range(std::string(what) + " " + std::to_string(index) + " of " +
                            std::to_string(nodes.size()));
}

}  // namespace

double TransferFunctionEdit::clampBetween(const Nodes& nodes, std::size_t index, double hu) {
  if (!std::isfinite(hu)) throw std::invalid_argument("HU is not finite");
  if (index > 0) hu = std::max(hu, nodes[index - 1].hu + kMinGapHu);
  if (index + 1 < nodes.size()) hu = std::min(hu, nodes[index + 1].hu - kMinGapHu);
  // Neighbours closer than two gaps: the point stays where it is.
  if (index > 0 && index + 1 < nodes.size() &&
      nodes[index + 1].hu - nodes[index - 1].hu < 2 * kMinGapHu)
    hu = nodes[index].hu;
  return hu;
}

std::size_t TransferFunctionEdit::indexOf(const Nodes& nodes, double hu) {
  return static_cast<std::size_t>(
      std::find_if(nodes.begin(), nodes.end(), [hu](const auto& n) { return n.hu == hu; }) -
      nodes.begin());
}

std::size_t TransferFunctionEdit::addOpacityPoint(double hu, double opacity) {
  if (!std::isfinite(hu)) throw std::invalid_argument("HU is not finite");
  tf_.addOpacity(hu, clamp01(opacity, "opacity"));
  return indexOf(tf_.opacityNodes(), hu);
}

double TransferFunctionEdit::moveOpacityPoint(std::size_t index, double hu, double opacity) {
  const Nodes& nodes = tf_.opacityNodes();
  checkIndex(nodes, index, "opacity point");
  const double at = clampBetween(nodes, index, hu);
  const double value = clamp01(opacity, "opacity");
  // Between its neighbours, so it goes back in at the same index.
  tf_.removeOpacity(index);
  tf_.addOpacity(at, value);
  return at;
}

bool TransferFunctionEdit::removeOpacityPoint(std::size_t index) {
  checkIndex(tf_.opacityNodes(), index, "opacity point");
  if (tf_.opacityNodes().size() == 1) return false;
  tf_.removeOpacity(index);
  return true;
}

std::size_t TransferFunctionEdit::addColorStop(double hu, const Rgb& rgb) {
  if (!std::isfinite(hu)) throw std::invalid_argument("HU is not finite");
  tf_.addColor(hu, clampRgb(rgb));
  return indexOf(tf_.colorNodes(), hu);
}

double TransferFunctionEdit::moveColorStop(std::size_t index, double hu) {
  const Nodes& nodes = tf_.colorNodes();
  checkIndex(nodes, index, "colour stop");
  const double at = clampBetween(nodes, index, hu);
  const auto v = nodes[index].value;
  tf_.removeColor(index);
  tf_.addColor(at, {v[0], v[1], v[2]});
  return at;
}

void TransferFunctionEdit::recolorStop(std::size_t index, const Rgb& rgb) {
  checkIndex(tf_.colorNodes(), index, "colour stop");
  tf_.addColor(tf_.colorNodes()[index].hu, clampRgb(rgb));  // same HU: replaced in place
}

bool TransferFunctionEdit::removeColorStop(std::size_t index) {
  checkIndex(tf_.colorNodes(), index, "colour stop");
  if (tf_.colorNodes().size() == 1) return false;
  tf_.removeColor(index);
  return true;
}

}  // namespace cardio
