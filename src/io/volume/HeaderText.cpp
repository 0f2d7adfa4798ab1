#include "io/volume/HeaderText.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace cardio {

namespace {

std::string withDigits(double v, int significant) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.*g", significant, v);
  return buffer;
}

}  // namespace

std::string HeaderText::lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

bool HeaderText::endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string HeaderText::trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return "";
  return s.substr(first, s.find_last_not_of(" \t\r\n") - first + 1);
}

std::string HeaderText::printable(std::string s) {
  for (char& c : s)
    if (!std::isprint(static_cast<unsigned char>(c))) c = '?';
  return s;
}

std::string HeaderText::exact(double v) { return withDigits(v, 17); }

std::string HeaderText::shortest(double v) { return withDigits(v, 10); }

std::vector<double> HeaderText::numbers(const std::string& text, const std::string& path,
                                        const std::string& field) {
  std::istringstream in(text);
  std::vector<double> out;
  std::string token;
  while (in >> token) {
    try {
      std::size_t used = 0;
      const double d = std::stod(token, &used);
      if (used == token.size() && std::isfinite(d)) {
        out.push_back(d);
        continue;
      }
    } catch (const std::exception&) {
    }
    throw std::invalid_argument(path + ": " + field + " holds '" + token + "', not a number");
  }
  return out;
}

std::vector<double> HeaderText::numbers(const std::string& text, std::size_t count,
                                        const std::string& path, const std::string& field) {
  std::vector<double> out = numbers(text, path, field);
  if (out.size() != count)
    throw std::invalid_argument(path + ": " + field + " needs " + std::to_string(count) +
                                " numbers, got '" + text + "'");
  return out;
}

double HeaderText::number(const std::string& text, const std::string& path,
                          const std::string& field) {
  return numbers(text, 1, path, field)[0];
}

std::vector<int> HeaderText::dimensions(const std::string& text, std::size_t count,
                                        const std::string& path, const std::string& field) {
  std::vector<int> out;
  for (double v : numbers(text, count, path, field)) {
    if (v < 1 || v > 65536 || v != std::floor(v))
      throw std::invalid_argument(path + ": impossible dimensions " + field + " '" + text + "'");
    out.push_back(static_cast<int>(v));
  }
  return out;
}

std::string HeaderText::layout(const std::vector<int>& sizes, const std::string& type) {
  std::string s;
  for (int n : sizes) s += (s.empty() ? "" : "x") + std::to_string(n);
  return s + " " + type;
}

}  // namespace cardio
