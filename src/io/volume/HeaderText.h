#pragma once
// The text of MetaImage and NRRD headers (and NIfTI's description): field values parsed with
// errors naming the file and the field, numbers written back exactly.
#include <cstddef>
#include <string>
#include <vector>

namespace cardio {

class HeaderText {
 public:
  static std::string lower(std::string s);
  static bool endsWith(const std::string& s, const std::string& suffix);
  static std::string trim(const std::string& s);
  // Header text quoted in a message, binary garbage shown as '?'.
  static std::string printable(std::string s);

  // 17 significant digits, so a double reads back bit-exact.
  static std::string exact(double v);
  // 10 significant digits, for text with little room (NIfTI's description).
  static std::string shortest(double v);

  // Finite numbers of a field, e.g. "0.957 0.957 1.5"; throws naming the file and the field.
  static std::vector<double> numbers(const std::string& text, const std::string& path,
                                     const std::string& field);
  // Exactly `count` of them.
  static std::vector<double> numbers(const std::string& text, std::size_t count,
                                     const std::string& path, const std::string& field);
  static double number(const std::string& text, const std::string& path, const std::string& field);
  // Dimensions as a header states them, refused (with the values) unless positive integers.
  static std::vector<int> dimensions(const std::string& text, std::size_t count,
                                     const std::string& path, const std::string& field);

  // "7x5x4 MET_SHORT": the voxel layout a size message quotes.
  static std::string layout(const std::vector<int>& sizes, const std::string& type);
};

}  // namespace cardio
