#pragma once
// Minimal option parsing for subcommands: `--key value`, `--flag`, and positionals. Unknown or
// malformed options raise UsageError, which main() turns into exit status 2 with the message.
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace cardio {

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class ArgParser {
 public:
  // `valued` options take a value, `flags` do not; `--help` is always accepted.
  ArgParser(const std::vector<std::string>& args, std::set<std::string> valued,
            std::set<std::string> flags = {});

  bool has(const std::string& name) const;
  std::optional<std::string> value(const std::string& name) const;
  std::string value(const std::string& name, const std::string& fallback) const;
  double number(const std::string& name, double fallback) const;
  int integer(const std::string& name, int fallback) const;
  const std::vector<std::string>& positionals() const { return positionals_; }
  bool helpRequested() const { return has("help"); }

 private:
  std::vector<std::pair<std::string, std::string>> options_;
  std::vector<std::string> positionals_;
};

}  // namespace cardio
