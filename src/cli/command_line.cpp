#include "cli/command_line.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>

namespace wp::cli {

CommandLine::CommandLine(const std::vector<std::string>& args,
                         const std::set<std::string>& valueOptions,
                         const std::set<std::string>& flagOptions) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    // "-5" and "-.5" are values (a negative number), not options.
    const bool looksNumeric =
        a.size() > 1 && (std::isdigit(static_cast<unsigned char>(a[1])) || a[1] == '.');
    if (a.size() > 1 && a[0] == '-' && !looksNumeric) {
      if (valueOptions.count(a)) {
        if (i + 1 >= args.size()) throw UsageError("option " + a + " needs a value");
        if (values_.count(a)) throw UsageError("option " + a + " given twice");
        values_[a] = args[++i];
      } else if (flagOptions.count(a)) {
        flags_.insert(a);
      } else {
        throw UsageError("unknown option " + a);
      }
    } else {
      positional_.push_back(a);
    }
  }
}

const std::string& CommandLine::onlyPositional(const char* what) const {
  if (positional_.empty()) throw UsageError(std::string("missing ") + what);
  if (positional_.size() > 1) throw UsageError("unexpected argument " + positional_[1]);
  return positional_[0];
}

std::optional<std::string> CommandLine::value(const std::string& name) const {
  const auto it = values_.find(name);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

std::string CommandLine::required(const std::string& name) const {
  const auto v = value(name);
  if (!v) throw UsageError("missing option " + name);
  return *v;
}

std::optional<std::int64_t> CommandLine::integer(const std::string& name, std::int64_t lo,
                                                 std::int64_t hi) const {
  const auto v = value(name);
  if (!v) return std::nullopt;
  std::int64_t result = 0;
  const char* end = v->data() + v->size();
  const auto [ptr, ec] = std::from_chars(v->data(), end, result);
  if (v->empty() || ec == std::errc::result_out_of_range) {
    throw InputError(name + " '" + *v + "' is not a whole number in range");
  }
  if (ec != std::errc() || ptr != end)
    throw InputError(name + " '" + *v + "' is not a whole number");
  if (result < lo || result > hi) {
    throw InputError(name + " must be from " + std::to_string(lo) + " to " + std::to_string(hi) +
                     ", not " + *v);
  }
  return result;
}

std::optional<double> CommandLine::number(const std::string& name) const {
  const auto v = value(name);
  if (!v) return std::nullopt;
  double result = 0;
  const char* end = v->data() + v->size();
  const auto [ptr, ec] = std::from_chars(v->data(), end, result);
  if (v->empty() || ec != std::errc() || ptr != end || !std::isfinite(result)) {
    throw InputError(name + " '" + *v + "' is not a finite number");
  }
  return result;
}

}  // namespace wp::cli
