#pragma once
// Piecewise-linear colour and opacity over HU. Opacity is given per unit length: a node's
// opacity is the alpha of a slab `unitDistanceMm` thick, so a renderer can turn it into an
// extinction coefficient tau = -ln(1 - alpha) / unit and correct for any step it takes.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace cardio {

using Rgb = std::array<double, 3>;

class TransferFunction {
 public:
  explicit TransferFunction(double unitDistanceMm = 1.0);

  // The preset file format (data/presets/transfer-functions/*.json): {"unit_distance_mm": 1,
  // "opacity": [{"hu": -1024, "opacity": 0}, ...], "color": [{"hu": 80, "rgb": [r, g, b]}, ...]}.
  // Throws std::invalid_argument saying what is wrong (the caller names the file).
  static TransferFunction fromJson(const std::string& text);
  // The same format; fromJson(toJson()) gives back identical nodes.
  std::string toJson(const std::string& description = "") const;

  void addColor(double hu, const Rgb& rgb);
  void addOpacity(double hu, double opacityPerUnit);
  // Drop the node at `index` (HU order); std::out_of_range past the end.
  void removeColor(std::size_t index);
  void removeOpacity(std::size_t index);
  void clear();

  Rgb color(double hu) const;
  double opacity(double hu) const;     // per unit distance, in [0, 1)
  double extinction(double hu) const;  // tau in 1/mm
  // Largest opacity over [huLo, huHi]: zero means samples there are invisible, so a renderer
  // may skip them (empty-space skipping is classified with this).
  double maxOpacity(double huLo, double huHi) const;
  double unitDistanceMm() const { return unitDistanceMm_; }
  // Bumped on every change so renderers know when to rebuild tables or reclassify blocks.
  std::uint64_t revision() const { return revision_; }

  // RGB colour and tau at `size` evenly spaced HU nodes from huMin to huMax (inclusive).
  std::vector<float> lookupTable(int size, double huMin, double huMax) const;

  // The nodes in HU order, for handing the same function to VTK's mappers. Colour nodes hold
  // r, g, b; opacity nodes hold the opacity per unit distance in value[0].
  struct Node {
    double hu;
    std::array<double, 3> value;
    bool operator==(const Node& o) const { return hu == o.hu && value == o.value; }
  };
  // The same function: equal nodes and unit distance (the revision counter does not count).
  bool operator==(const TransferFunction& o) const {
    return unitDistanceMm_ == o.unitDistanceMm_ && color_ == o.color_ && opacity_ == o.opacity_;
  }
  const std::vector<Node>& colorNodes() const { return color_; }
  const std::vector<Node>& opacityNodes() const { return opacity_; }

 private:
  static void insert(std::vector<Node>& nodes, const Node& node);
  static std::array<double, 3> evaluate(const std::vector<Node>& nodes, double hu);

  double unitDistanceMm_;
  std::vector<Node> color_;
  std::vector<Node> opacity_;  // value[0] used
  std::uint64_t revision_ = 1;
};

}  // namespace cardio
