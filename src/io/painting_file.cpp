#include "io/painting_file.h"

#include "io/atomic_file.h"
#include "io/json_fields.h"

#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <unordered_map>
#include <utility>

namespace wp {
namespace {

using namespace json_fields;

// The parameters as they are named in files, next to the struct's members.
struct ParamField {
  const char* key;
  double Params::*member;
};
constexpr ParamField kParamFields[] = {
    {"first_action_distance", &Params::firstActionDistance},
    {"second_action_distance", &Params::secondActionDistance},
    {"first_rest_distance", &Params::firstRestDistance},
    {"second_rest_distance", &Params::secondRestDistance},
    {"stiffness", &Params::stiffness},
    {"interval", &Params::interval},
    {"particle_radius", &Params::particleRadius},
};

Params readParams(const Json& root) {
  const Json& j = objectField(root, "", "params");
  Params p;
  for (const ParamField& f : kParamFields) p.*f.member = numberField(j, "params", f.key);
  const std::string problem = validate(p);
  if (!problem.empty()) fail("params", problem);
  return p;
}

Canvas readCanvas(const Json& root) {
  const Json& j = objectField(root, "", "canvas");
  Canvas c;
  c.width = static_cast<int>(integerField(j, "canvas", "width", 1, kMaxCanvasSide));
  c.height = static_cast<int>(integerField(j, "canvas", "height", 1, kMaxCanvasSide));
  return c;
}

std::vector<double> readCoordinates(const Json& particles, const char* key) {
  const Json& array = arrayField(particles, "particles", key);
  const std::string path = join("particles", key);
  if (array.size() > kMaxParticles) {
    fail(path, std::to_string(array.size()) + " particles, more than the limit of " +
                   std::to_string(kMaxParticles));
  }
  std::vector<double> values;
  values.reserve(array.size());
  for (std::size_t i = 0; i < array.size(); ++i) {
    const double v = number(array[i], at(path, i));
    if (!(std::abs(v) <= kMaxCoordinate)) {
      fail(at(path, i), "coordinate out of range (at most 1e9 from the origin)");
    }
    values.push_back(v);
  }
  return values;
}

Particles readParticles(const Json& root) {
  const Json& j = objectField(root, "", "particles");
  const std::vector<double> x = readCoordinates(j, "x");
  const std::vector<double> y = readCoordinates(j, "y");
  const Json& region = arrayField(j, "particles", "region");
  if (y.size() != x.size() || region.size() != x.size()) {
    fail("particles", "x, y and region must have equal lengths, but have " +
                          std::to_string(x.size()) + ", " + std::to_string(y.size()) + " and " +
                          std::to_string(region.size()));
  }
  // The file's IDs may be any non-negative integers; they are relabelled below, so a
  // temporary 64-bit copy keeps distinct values distinct.
  std::vector<std::int64_t> ids(region.size());
  for (std::size_t i = 0; i < region.size(); ++i) {
    ids[i] =
        integer(region[i], at("particles.region", i), 0, std::numeric_limits<std::int64_t>::max());
  }
  Particles water;
  water.position.reserve(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) water.position.emplace_back(x[i], y[i]);
  // Canonical labels: first appearance order. Distinct 64-bit values map to distinct labels.
  std::unordered_map<std::int64_t, RegionId> label;
  label.reserve(ids.size());
  water.region.reserve(ids.size());
  for (std::int64_t id : ids) {
    const auto [it, inserted] = label.try_emplace(id, static_cast<RegionId>(label.size()));
    water.region.push_back(it->second);
  }
  return water;
}

Painting readPainting(const Json& root) {
  if (!root.is_object())
    fail("", std::string("not a painting: the top level must be an object, not ") + typeName(root));
  const auto format = root.find("format");
  if (format == root.end() || !format->is_string() || *format != "waterpaint") {
    fail("", "not a Waterpaint painting (\"format\" must be \"waterpaint\")");
  }
  const std::int64_t version =
      integerField(root, "", "version", 1, std::numeric_limits<std::int32_t>::max());
  if (version > kPaintingFormatVersion) {
    fail("version", "the painting was written by a newer Waterpaint (format version " +
                        std::to_string(version) + "); this one reads version " +
                        std::to_string(kPaintingFormatVersion));
  }
  Painting p;
  p.canvas = readCanvas(root);
  p.params = readParams(root);
  p.water = readParticles(root);
  if (root.contains("step")) {
    p.step = static_cast<std::uint64_t>(
        integerField(root, "", "step", 0, std::numeric_limits<std::int64_t>::max()));
  }
  return p;
}

}  // namespace

void appendNumber(std::string& out, double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  std::string_view text(buffer, static_cast<std::size_t>(result.ptr - buffer));
  // "-0" would read back as the integer 0 and lose its sign bit.
  if (text == "-0") text = "-0.0";
  out.append(text);
}

bool parsePainting(std::string_view text, Painting& out, std::string& error) {
  try {
    Painting p = readPainting(parse(text));
    out = std::move(p);
    return true;
  } catch (const FieldError& e) {
    error = e.what();
  } catch (const std::exception& e) {  // e.g. out of memory on a hostile file
    error = std::string("cannot read the painting: ") + e.what();
  }
  return false;
}

bool loadPainting(const std::string& path, Painting& out, std::string& error) {
  std::string text;
  if (!readFile(path, kMaxPaintingFileBytes, text, error)) return false;
  if (!parsePainting(text, out, error)) {
    error = path + ": " + error;
    return false;
  }
  return true;
}

std::string serializePainting(const Painting& painting) {
  const Params& p = painting.params;
  std::string out;
  out.reserve(128 + painting.water.size() * 48);
  out += "{\n  \"format\": \"waterpaint\",\n  \"version\": ";
  out += std::to_string(kPaintingFormatVersion);
  out += ",\n  \"canvas\": {\"width\": " + std::to_string(painting.canvas.width) +
         ", \"height\": " + std::to_string(painting.canvas.height) + "},\n  \"params\": {";
  bool first = true;
  for (const ParamField& f : kParamFields) {
    out += first ? "\"" : ", \"";
    first = false;
    out += f.key;
    out += "\": ";
    appendNumber(out, p.*f.member);
  }
  out += "},\n  \"step\": " + std::to_string(painting.step) + ",\n  \"particles\": {\n    \"x\": [";
  const Particles& w = painting.water;
  for (std::size_t i = 0; i < w.size(); ++i) {
    if (i) out += ',';
    appendNumber(out, w.position[i].x());
  }
  out += "],\n    \"y\": [";
  for (std::size_t i = 0; i < w.size(); ++i) {
    if (i) out += ',';
    appendNumber(out, w.position[i].y());
  }
  out += "],\n    \"region\": [";
  for (std::size_t i = 0; i < w.size(); ++i) {
    if (i) out += ',';
    out += std::to_string(w.region[i]);
  }
  out += "]\n  }\n}\n";
  return out;
}

bool savePainting(const std::string& path, const Painting& painting, std::string& error) {
  for (std::size_t i = 0; i < painting.water.size(); ++i) {
    const Vec2& q = painting.water.position[i];
    if (!std::isfinite(q.x()) || !std::isfinite(q.y())) {
      error = "cannot save: particle " + std::to_string(i) + " has a position that is not finite";
      return false;
    }
  }
  return writeFileAtomically(path, serializePainting(painting), error);
}

}  // namespace wp
