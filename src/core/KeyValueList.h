#pragma once
// `key=value,key=value` option lists, as in `phantom:hr=72,size=192` and `synthetic:hr=72`.
#include <map>
#include <set>
#include <string>

namespace cardio {

class KeyValueList {
 public:
  // Throws std::invalid_argument naming `what` for a malformed pair, a repeated key or a key
  // not in `known`.
  KeyValueList(const std::string& text, const std::set<std::string>& known,
               const std::string& what);

  bool has(const std::string& key) const { return values_.count(key) > 0; }
  std::string text(const std::string& key, const std::string& fallback) const;
  double number(const std::string& key, double fallback) const;
  int integer(const std::string& key, int fallback) const;

 private:
  std::string what_;
  std::map<std::string, std::string> values_;
};

}  // namespace cardio
