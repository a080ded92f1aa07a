// A small argument parser for waterpaint-cli: positional arguments, options with a value
// (`--steps 10`, `-o out.json`) and bare flags (`--invert`).
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace wp::cli {

// Wrong usage: exit 2 and the usage text.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Wrong input (a file, a value): exit 1 and one `error:` line.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class CommandLine {
 public:
  // Parses args; throws UsageError for an unknown option or one missing its value.
  CommandLine(const std::vector<std::string>& args, const std::set<std::string>& valueOptions,
              const std::set<std::string>& flagOptions);

  const std::vector<std::string>& positional() const { return positional_; }
  // The one positional argument the command takes; throws UsageError otherwise.
  const std::string& onlyPositional(const char* what) const;
  bool flag(const std::string& name) const { return flags_.count(name) != 0; }
  std::optional<std::string> value(const std::string& name) const;
  // An option the command cannot do without: a missing one is wrong usage.
  std::string required(const std::string& name) const;
  // A whole-number option in [lo, hi]; a bad value is wrong input (InputError).
  std::optional<std::int64_t> integer(const std::string& name, std::int64_t lo,
                                      std::int64_t hi) const;
  std::optional<double> number(const std::string& name) const;

 private:
  std::vector<std::string> positional_;
  std::map<std::string, std::string> values_;
  std::set<std::string> flags_;
};

}  // namespace wp::cli
