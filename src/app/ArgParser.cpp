#include "ArgParser.h"

#include <cmath>

namespace cardio {

ArgParser::ArgParser(const std::vector<std::string>& args, std::set<std::string> valued,
                     std::set<std::string> flags) {
  flags.insert("help");
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a.rfind("--", 0) != 0 || a.size() == 2) {
      positionals_.push_back(a);
      continue;
    }
    std::string name = a.substr(2), v;
    const auto eq = name.find('=');
    const bool inlineValue = eq != std::string::npos;
    if (inlineValue) {
      v = name.substr(eq + 1);
      name = name.substr(0, eq);
    }
    if (flags.count(name) && !inlineValue) {
      options_.emplace_back(name, "");
    } else if (valued.count(name)) {
      if (!inlineValue) {
        if (i + 1 >= args.size()) throw UsageError("option --" + name + " needs a value");
        v = args[++i];
      }
      options_.emplace_back(name, v);
    } else {
      throw UsageError("unknown option --" + name);
    }
  }
}

bool ArgParser::has(const std::string& name) const {
  for (const auto& o : options_)
    if (o.first == name) return true;
  return false;
}

std::optional<std::string> ArgParser::value(const std::string& name) const {
  std::optional<std::string> v;
  for (const auto& o : options_)
    if (o.first == name) v = o.second;
  return v;
}

std::string ArgParser::value(const std::string& name, const std::string& fallback) const {
  return value(name).value_or(fallback);
}

double ArgParser::number(const std::string& name, double fallback) const {
  const auto v = value(name);
  if (!v) return fallback;
  try {
    std::size_t used = 0;
    const double d = std::stod(*v, &used);
    if (used == v->size() && std::isfinite(d)) return d;
  } catch (const std::exception&) {
  }
  throw UsageError("option --" + name + " expects a number, got '" + *v + "'");
}

int ArgParser::integer(const std::string& name, int fallback) const {
  const double d = number(name, fallback);
  if (d != std::floor(d) || std::abs(d) > 1e9)
    throw UsageError("option --" + name + " expects an integer");
  return static_cast<int>(d);
}

}  // namespace cardio
