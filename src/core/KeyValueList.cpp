#include "core/KeyValueList.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace cardio {

KeyValueList::KeyValueList(const std::string& text, const std::set<std::string>& known,
                           const std::string& what)
    : what_(what) {
  std::istringstream in(text);
  std::string pair;
  while (std::getline(in, pair, ',')) {
    if (pair.empty()) continue;
    const auto eq = pair.find('=');
    if (eq == std::string::npos || eq == 0)
      throw std::invalid_argument(what + ": expected key=value, got '" + pair + "'");
    const std::string key = pair.substr(0, eq);
    if (!known.count(key)) {
      std::string list;
      for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
      throw std::invalid_argument(what + ": unknown key '" + key + "' (known: " + list + ")");
    }
    if (!values_.emplace(key, pair.substr(eq + 1)).second)
      throw std::invalid_argument(what + ": key '" + key + "' given twice");
  }
}

std::string KeyValueList::text(const std::string& key, const std::string& fallback) const {
  const auto it = values_.find(key);
  return it == values_.end() ? fallback : it->second;
}

double KeyValueList::number(const std::string& key, double fallback) const {
  const auto it = values_.find(key);
  if (it == values_.end()) return fallback;
  try {
    std::size_t used = 0;
    const double d = std::stod(it->second, &used);
    if (used == it->second.size() && std::isfinite(d)) return d;
  } catch (const std::exception&) {
  }
  throw std::invalid_argument(what_ + ": " + key + " expects a number, got '" + it->second + "'");
}

int KeyValueList::integer(const std::string& key, int fallback) const {
  const double d = number(key, fallback);
  if (d != std::floor(d) || std::abs(d) > 1e9)
    throw std::invalid_argument(what_ + ": " + key + " expects an integer");
  return static_cast<int>(d);
}

}  // namespace cardio
