// Reading typed fields out of parsed JSON with messages that name the field's path.
// Shared by every JSON format we read (paintings, brush scripts). Internal to waterpaint_io
// (its .cpp files include it by its bare name; nlohmann-json is private to io).
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <stdexcept>
#include <string>

namespace wp::json_fields {

using Json = nlohmann::json;

// Thrown inside the readers, caught at their boundary and turned into an error string.
struct FieldError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

[[noreturn]] inline void fail(const std::string& path, const std::string& what) {
  throw FieldError(path.empty() ? what : path + ": " + what);
}

inline std::string join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

inline std::string at(const std::string& path, std::size_t index) {
  return path + "[" + std::to_string(index) + "]";
}

inline const char* typeName(const Json& j) {
  if (j.is_number_integer() || j.is_number_unsigned()) return "a whole number";
  if (j.is_number()) return "a number with a fraction";
  return j.type_name();
}

inline const Json& member(const Json& object, const std::string& path, const char* key) {
  if (!object.is_object()) fail(path, std::string("must be an object, not ") + typeName(object));
  const auto it = object.find(key);
  if (it == object.end()) fail(join(path, key), "missing");
  return *it;
}

inline const Json& objectField(const Json& object, const std::string& path, const char* key) {
  const Json& j = member(object, path, key);
  if (!j.is_object()) fail(join(path, key), std::string("must be an object, not ") + typeName(j));
  return j;
}

inline const Json& arrayField(const Json& object, const std::string& path, const char* key) {
  const Json& j = member(object, path, key);
  if (!j.is_array()) fail(join(path, key), std::string("must be an array, not ") + typeName(j));
  return j;
}

inline double number(const Json& j, const std::string& path) {
  if (!j.is_number()) fail(path, std::string("must be a number, not ") + typeName(j));
  return j.get<double>();
}

inline double numberField(const Json& object, const std::string& path, const char* key) {
  return number(member(object, path, key), join(path, key));
}

// A whole number in [lo, hi].
inline std::int64_t integer(const Json& j, const std::string& path, std::int64_t lo,
                            std::int64_t hi) {
  const auto outOfRange = [&](const std::string& value) {
    fail(path,
         value + " is out of range (" + std::to_string(lo) + " to " + std::to_string(hi) + ")");
  };
  if (j.is_number_unsigned()) {  // nlohmann reads every non-negative integer as unsigned
    const std::uint64_t v = j.get<std::uint64_t>();
    if (v > static_cast<std::uint64_t>(hi)) outOfRange(std::to_string(v));
    if (static_cast<std::int64_t>(v) < lo) outOfRange(std::to_string(v));
    return static_cast<std::int64_t>(v);
  }
  if (!j.is_number_integer()) fail(path, std::string("must be a whole number, not ") + typeName(j));
  const std::int64_t v = j.get<std::int64_t>();
  if (v < lo || v > hi) outOfRange(std::to_string(v));
  return v;
}

inline std::int64_t integerField(const Json& object, const std::string& path, const char* key,
                                 std::int64_t lo, std::int64_t hi) {
  return integer(member(object, path, key), join(path, key), lo, hi);
}

inline std::string stringField(const Json& object, const std::string& path, const char* key) {
  const Json& j = member(object, path, key);
  if (!j.is_string()) fail(join(path, key), std::string("must be a string, not ") + typeName(j));
  return j.get<std::string>();
}

// Parses text as JSON; a syntax error becomes a FieldError that says where.
inline Json parse(std::string_view text) {
  try {
    return Json::parse(text.begin(), text.end());
  } catch (const Json::exception& e) {
    std::string what = e.what();
    // nlohmann's messages start with "[json.exception.parse_error.101] "; drop the tag.
    const std::size_t tag = what.find("] ");
    if (tag != std::string::npos) what = what.substr(tag + 2);
    fail("", "not valid JSON: " + what);
  }
}

}  // namespace wp::json_fields
