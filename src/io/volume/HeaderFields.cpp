#include "io/volume/HeaderFields.h"

namespace cardio {

bool HeaderFields::has(const std::string& key) const { return fields.count(key) > 0; }

std::string HeaderFields::get(const std::string& key, const std::string& fallback) const {
  const auto it = fields.find(key);
  return it == fields.end() ? fallback : it->second;
}

std::string HeaderFields::first(std::initializer_list<const char*> keys) const {
  for (const char* k : keys)
    if (has(k)) return get(k);
  return "";
}

}  // namespace cardio
