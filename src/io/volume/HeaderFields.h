#pragma once
// The fields of a MetaImage or NRRD text header, as the format's reader split them.
#include <cstdint>
#include <initializer_list>
#include <ios>
#include <map>
#include <string>

namespace cardio {

struct HeaderFields {
  // Longer headers are refused: a binary file read as text would otherwise be scanned whole.
  static constexpr std::streamoff kMaxBytes = 1 << 20;

  std::map<std::string, std::string> fields;
  std::map<std::string, std::string> keyValues;  // NRRD "key:=value"
  std::uint64_t bytes = 0;                       // where attached data starts

  bool has(const std::string& key) const;
  std::string get(const std::string& key, const std::string& fallback = "") const;
  // The first of several synonyms present, as MetaIO accepts Offset/Origin/Position.
  std::string first(std::initializer_list<const char*> keys) const;
};

}  // namespace cardio
