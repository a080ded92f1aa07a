#include "io/painting_file.h"

#include "io/atomic_file.h"
#include "io/internal/base64.h"
#include "io/internal/json_fields.h"
#include "io/internal/painting_file_json.h"
#include "io/internal/symmetry_json.h"
#include "model/limits.h"
#include "sim/stepper.h"
#include "sim/tilt.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <functional>
#include <limits>
#include <utility>

namespace wp {

// Every coordinate this reader accepts (kMaxCanvasCoordinate) is stepped by the fast path.
static_assert(kMaxCanvasCoordinate * 1000 <= kMaxFastPathCoordinate,
              "water read from a file must be stepped by the fast path");

namespace {

using namespace json_fields;

// The parameters as files name them: sim/params.h's table. The method's are in every file;
// the inks' rates (version 6) and the card's tilt (version 7) are optional: absent, they
// are 0 (the tilt's direction +y), and they are written only where the rates are not 0 and
// the card is tilted, so a painting without them is the file it was.
// A version-1 file has no cohesion: it was simulated with S8 at any distance, so it opens
// as unbounded and goes on exactly as it would have. From version 2 the field is required.
}  // namespace

Params readParams(const Json& parent, const std::string& parentPath, std::int64_t version) {
  const Json& j = objectField(parent, parentPath, "params");
  const std::string path = join(parentPath, "params");
  Params p;
  for (const ParamInfo& f : kParams)
    if (f.group == ParamGroup::Method) p.*f.member = numberField(j, path, f.key);
  if (version < 2) {
    p.cohesion = Cohesion::Unbounded;
  } else {
    const std::string name = stringField(j, path, "cohesion");
    const auto cohesion = parseCohesion(name);
    if (!cohesion) {
      fail(join(path, "cohesion"),
           "unknown cohesion \"" + name + "\" (second_action_distance or unbounded)");
    }
    p.cohesion = *cohesion;
  }
  for (const ParamInfo& f : kParams) {
    if (f.group == ParamGroup::Method || !j.contains(f.key)) continue;
    const double v = numberField(j, path, f.key);
    if (f.group == ParamGroup::Inks && !(v >= 0 && std::isfinite(v)))
      fail(join(path, f.key), "must be a finite number, 0 or more");
    p.*f.member = v;  // the tilt's ranges: validate's
  }
  const std::string problem = validate(p);
  if (!problem.empty()) fail(path, problem);
  return p;
}

Canvas readCanvas(const Json& root) {
  const Json& j = objectField(root, "", "canvas");
  Canvas c;
  c.width = static_cast<int>(integerField(j, "canvas", "width", 1, kMaxCanvasSide));
  c.height = static_cast<int>(integerField(j, "canvas", "height", 1, kMaxCanvasSide));
  return c;
}

namespace {

std::vector<double> readCoordinates(const Json& particles, const std::string& particlesPath,
                                    const char* key) {
  const Json& array = arrayField(particles, particlesPath, key);
  const std::string path = join(particlesPath, key);
  if (array.size() > kMaxParticles) {
    fail(path, std::to_string(array.size()) + " particles, more than the limit of " +
                   std::to_string(kMaxParticles));
  }
  std::vector<double> values;
  values.reserve(array.size());
  for (std::size_t i = 0; i < array.size(); ++i) {
    const double v = number(array[i], at(path, i));
    if (!(std::abs(v) <= kMaxCanvasCoordinate)) {
      fail(at(path, i), "coordinate out of range (at most 1e9 from the origin)");
    }
    values.push_back(v);
  }
  return values;
}

}  // namespace

std::vector<Pigment> readPigment(const Json& object, const std::string& objectPath,
                                 std::size_t count, double most) {
  std::vector<Pigment> inks(count, Pigment::Zero());
  if (!object.contains("pigment")) return inks;  // all clear
  const Json& array = arrayField(object, objectPath, "pigment");
  const std::string path = join(objectPath, "pigment");
  if (array.size() != 3 * count) {
    fail(path, "must hold 3 numbers for each of the " + std::to_string(count) +
                   " particles, but has " + std::to_string(array.size()));
  }
  for (std::size_t i = 0; i < array.size(); ++i) {
    const double v = number(array[i], at(path, i));
    if (!(v >= 0 && v <= most)) {
      fail(at(path, i), "a pigment must be a finite number from 0 to " +
                            std::string(most == kMaxPigment ? "1e6" : "2e6"));
    }
    inks[i / 3][static_cast<Eigen::Index>(i % 3)] = v;
  }
  return inks;
}

Particles readParticles(const Json& parent, const std::string& parentPath, const char* key) {
  const Json& j = objectField(parent, parentPath, key);
  const std::string path = join(parentPath, key);
  const std::vector<double> x = readCoordinates(j, path, "x");
  const std::vector<double> y = readCoordinates(j, path, "y");
  const Json& region = arrayField(j, path, "region");
  if (y.size() != x.size() || region.size() != x.size()) {
    fail(path, "x, y and region must have equal lengths, but have " + std::to_string(x.size()) +
                   ", " + std::to_string(y.size()) + " and " + std::to_string(region.size()));
  }
  // The file's IDs may be any non-negative integers; they are relabelled below, so a
  // temporary 64-bit copy keeps distinct values distinct.
  std::vector<std::int64_t> ids(region.size());
  for (std::size_t i = 0; i < region.size(); ++i) {
    ids[i] = integer(region[i], at(join(path, "region"), i), 0,
                     std::numeric_limits<std::int64_t>::max());
  }
  Particles water;
  water.position.reserve(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) water.position.emplace_back(x[i], y[i]);
  canonicalLabels(ids, water.region);  // first appearance order, as the format promises
  assert(isCanonical(water.region));
  water.pigment = readPigment(j, path, x.size(), kMaxPigment);
  if (j.contains("stain")) {
    const Json& stain = objectField(j, path, "stain");
    const std::string stainPath = join(path, "stain");
    const std::vector<double> sx = readCoordinates(stain, stainPath, "x");
    const std::vector<double> sy = readCoordinates(stain, stainPath, "y");
    if (sy.size() != sx.size()) {
      fail(stainPath, "x and y must have equal lengths, but have " + std::to_string(sx.size()) +
                          " and " + std::to_string(sy.size()));
    }
    const std::vector<Pigment> inks = readPigment(stain, stainPath, sx.size(), kMaxStainPigment);
    for (std::size_t i = 0; i < sx.size(); ++i) water.stain.add(Vec2(sx[i], sy[i]), inks[i]);
    if (stain.contains("drying_steps")) {
      water.stain.dryingSteps = static_cast<std::uint64_t>(integerField(
          stain, stainPath, "drying_steps", 0, std::numeric_limits<std::int64_t>::max()));
    }
  }
  return water;
}

namespace {

// The settings sections. Each `visit` lists a struct's fields once, with their names in
// files and their valid ranges; the reader and the writer below both walk these lists.
// The ranges are model/document.h's, the panels' too. A number outside its range is
// refused, except where the range is ClampedTo: then it is clamped into it.
struct ClampedTo {
  SettingRange range;
};
template <class V>
void visit(SheetSettings& s, V&& v) {
  v("color", s.color);
  v("texture", s.texture, kUnitRange);
  v("underlay", s.underlay);
  v("underlay_opacity", s.underlayOpacity, kUnitRange);
  v("underlay_scale", s.underlayScale, 0.0, 1000.0);
  v("underlay_x", s.underlayX, -kMaxCanvasCoordinate, kMaxCanvasCoordinate);
  v("underlay_y", s.underlayY, -kMaxCanvasCoordinate, kMaxCanvasCoordinate);
}
template <class V>
void visit(RenderSettings& s, V&& v) {
  v("light_x", s.lightX, -1.0, 1.0);
  v("light_y", s.lightY, -1.0, 1.0);
  v("light_z", s.lightZ, -1.0, 1.0);
  v("tint", s.tint);
  v("tint_strength", s.tintStrength, kUnitRange);
  v("refraction", s.refraction, ClampedTo{kRefractionRange});
  v("specular", s.specular, ClampedTo{kHighlightRange});
  v("shadow", s.shadow, kUnitRange);
  v("sky", s.sky, kSkyRange);
  v("drop_size", s.dropSize, kDropSizeRange);
}
template <class V>
void visit(BrushSettings& s, V&& v) {
  v("tool", s.tool);
  // The app's ranges (model/document.h), clamped: files of older versions, which accepted
  // radius 0.5 to 1000 and flow 0.01 to 100, still open.
  v("radius", s.radius, ClampedTo{{kMinBrushRadius, kMaxBrushRadius}});
  v("flow", s.flow, ClampedTo{{kMinBrushFlow, kMaxBrushFlow}});
  v("ink", s.ink);
}
template <class V>
void visit(ViewSettings& s, V&& v) {
  v("zoom", s.zoom, ClampedTo{kZoomRange});
  v("center_x", s.centerX, -kMaxCanvasCoordinate, kMaxCanvasCoordinate);
  v("center_y", s.centerY, -kMaxCanvasCoordinate, kMaxCanvasCoordinate);
  v("show_particles", s.showParticles);
  v("show_water", s.showWater);
}

// Reads the fields that are present; the rest keep their defaults.
struct FieldReader {
  const Json& section;
  std::string path;

  const Json* find(const char* key) const {
    const auto it = section.find(key);
    return it == section.end() ? nullptr : &*it;
  }
  template <class T>
  void operator()(const char* key, T& out, double lo, double hi) const {
    const Json* j = find(key);
    if (!j) return;
    const double v = number(*j, join(path, key));
    if (!(v >= lo && v <= hi)) {
      fail(join(path, key), "must be from " + std::to_string(lo) + " to " + std::to_string(hi));
    }
    out = static_cast<T>(v);
  }
  template <class T>
  void operator()(const char* key, T& out, SettingRange range) const {
    (*this)(key, out, range.lo, range.hi);
  }
  template <class T>
  void operator()(const char* key, T& out, ClampedTo clamped) const {
    if (const Json* j = find(key))
      out = static_cast<T>(
          std::clamp(number(*j, join(path, key)), clamped.range.lo, clamped.range.hi));
  }
  void operator()(const char* key, bool& out) const {
    const Json* j = find(key);
    if (!j) return;
    if (!j->is_boolean())
      fail(join(path, key), std::string("must be true or false, not ") + typeName(*j));
    out = j->get<bool>();
  }
  void operator()(const char* key, std::string& out) const {
    if (find(key)) out = stringField(section, path, key);
  }
  void operator()(const char* key, Rgb& out) const {
    const Json* j = find(key);
    if (!j) return;
    const std::string here = join(path, key);
    if (!j->is_array() || j->size() != 3)
      fail(here, "must be an array of three numbers (red, green, blue)");
    float* channels[] = {&out.r, &out.g, &out.b};
    for (std::size_t c = 0; c < 3; ++c) {
      const double v = number((*j)[c], at(here, c));
      if (!(v >= 0 && v <= 1)) fail(at(here, c), "must be from 0 to 1");
      *channels[c] = static_cast<float>(v);
    }
  }
  void operator()(const char* key, Tool& out) const {
    if (!find(key)) return;
    const std::string name = stringField(section, path, key);
    const auto tool = parseTool(name);
    if (!tool)
      fail(join(path, key), "unknown tool \"" + name + "\" (paint, push, erase, drop or pull)");
    out = *tool;
  }
};

template <class S>
S readSection(const Json& root, const char* name) {
  S settings;
  const auto it = root.find(name);
  if (it == root.end()) return settings;
  if (!it->is_object()) fail(name, std::string("must be an object, not ") + typeName(*it));
  visit(settings, FieldReader{*it, name});
  return settings;
}

// The picture a painting carries (version 4): its type, its bytes in base64 and their hash,
// each checked: a damaged picture is refused with the painting, not drawn as garbage.
std::string hashText(std::uint64_t hash) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(hash));
  return text;
}

PictureRef readPicture(const Json& root) {
  const Json& j = objectField(root, "", "picture");
  const std::string type = stringField(j, "picture", "type");
  if (type != "png" && type != "jpeg") fail("picture.type", "\"" + type + "\" is not png or jpeg");
  const Json& text = member(j, "picture", "base64");
  if (!text.is_string())
    fail("picture.base64", std::string("must be a string, not ") + typeName(text));
  const std::string& digits = text.get_ref<const std::string&>();
  if (digits.size() / 4 * 3 > kMaxImageFileBytes + 2)
    fail("picture.base64",
         "more than the limit of " + std::to_string(kMaxImageFileBytes >> 20) + " MiB of picture");
  std::optional<std::string> bytes = decodeBase64(digits);
  if (!bytes) fail("picture.base64", "not base64");
  if (pictureFileType(*bytes) != type)
    fail("picture.base64", "the bytes are not a " + type + " file");
  PictureRef picture = carryPicture(type, std::move(*bytes));
  if (stringField(j, "picture", "fnv1a64") != hashText(picture->hash))
    fail("picture.fnv1a64", "does not match the picture's bytes: the file is damaged");
  return picture;
}

Document readDocument(const Json& root) {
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
  Document d;
  Painting& p = d.painting;
  p.canvas = readCanvas(root);
  p.params = readParams(root, "", version);
  p.water = readParticles(root, "", "particles");
  if (root.contains("step")) {
    p.step = static_cast<std::uint64_t>(
        integerField(root, "", "step", 0, std::numeric_limits<std::int64_t>::max()));
  }
  d.history = readHistory(root, p, version);
  d.sheet = readSection<SheetSettings>(root, "sheet");
  d.render = readSection<RenderSettings>(root, "render");
  d.brush = readSection<BrushSettings>(root, "brush");
  d.view = readSection<ViewSettings>(root, "view");
  if (root.contains("picture")) d.sheet.picture = readPicture(root);
  if (root.contains("symmetry")) d.brush.symmetry = readSymmetry(root["symmetry"], "symmetry");
  return d;
}

}  // namespace

namespace {

// The shortest text that reads back as exactly `value`, for doubles and floats alike.
template <class T>
void appendShortest(std::string& out, T value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  std::string_view text(buffer, static_cast<std::size_t>(result.ptr - buffer));
  // "-0" would read back as the integer 0 and lose its sign bit.
  if (text == "-0") text = "-0.0";
  out.append(text);
}

}  // namespace

void appendNumber(std::string& out, double value) {
  appendShortest(out, value);
}

namespace {

void appendString(std::string& out, const std::string& text) {
  out += Json(text).dump();
}

// Writes the fields of one settings section as `"name": {...}` on one line.
struct FieldWriter {
  std::string& out;
  bool first = true;

  void key(const char* name) {
    out += first ? "\"" : ", \"";
    first = false;
    out += name;
    out += "\": ";
  }
  // A number, whatever its range (lo and hi, a SettingRange or ClampedTo).
  template <class Range, class... More>
  void operator()(const char* name, const float& v, Range, More...) {
    key(name);
    appendShortest(out, v);
  }
  template <class Range, class... More>
  void operator()(const char* name, const double& v, Range, More...) {
    key(name);
    appendNumber(out, v);
  }
  void operator()(const char* name, const bool& v) {
    key(name);
    out += v ? "true" : "false";
  }
  void operator()(const char* name, const std::string& v) {
    key(name);
    appendString(out, v);
  }
  void operator()(const char* name, const Rgb& v) {
    key(name);
    out += '[';
    FieldWriter channels{out};
    for (float c : {v.r, v.g, v.b}) {
      if (!channels.first) out += ", ";
      channels.first = false;
      appendShortest(out, c);
    }
    out += ']';
  }
  void operator()(const char* name, const Tool& v) {
    key(name);
    appendString(out, toolName(v));
  }
};

template <class S>
void writeSection(std::string& out, const char* name, S settings) {
  out += ",\n  \"";
  out += name;
  out += "\": {";
  visit(settings, FieldWriter{out});
  out += '}';
}

// Parses `text` and reads the painting, then `more` reads further members of the same parse.
bool parseWith(std::string_view text, Document& out, std::string& error,
               const std::function<void(const Json&)>& more) {
  try {
    const Json root = parse(text);
    Document d = readDocument(root);
    if (more) more(root);
    out = std::move(d);
    return true;
  } catch (const FieldError& e) {
    error = e.what();
  } catch (const std::exception& e) {  // e.g. out of memory on a hostile file
    error = std::string("cannot read the painting: ") + e.what();
  }
  return false;
}

}  // namespace

bool parseDocument(std::string_view text, Document& out, std::string& error) {
  return parseWith(text, out, error, {});
}

bool readPaintingFile(const std::string& path, Document& out, std::string& error,
                      const std::function<void(const Json& root)>& more) {
  std::string text;
  if (!readFile(path, kMaxPaintingFileBytes, text, error)) return false;
  if (!parseWith(text, out, error, more)) {
    error = path + ": " + error;
    return false;
  }
  return true;
}

bool loadParamsChange(const std::string& path, ParamsChange& out, std::string& error) {
  std::string text;
  if (!readFile(path, kMaxPaintingFileBytes, text, error)) return false;
  try {
    const Json root = parse(text);
    if (!root.is_object()) fail("", std::string("must be an object, not ") + typeName(root));
    ParamsChange change;
    if (root.contains("format")) {  // a painting: all of its parameters
      if (root["format"] != "waterpaint") fail("format", "not a Waterpaint painting");
      const std::int64_t version = integerField(root, "", "version", 1, kPaintingFormatVersion);
      const Params p = readParams(root, "", version);
      for (const ParamInfo& f : kParams) change.values.emplace_back(f.member, p.*f.member);
      change.cohesion = p.cohesion;
    } else {
      for (const auto& [key, value] : root.items()) {
        if (key == "cohesion") {
          const std::string name = stringField(root, "", "cohesion");
          change.cohesion = parseCohesion(name);
          if (!change.cohesion) {
            fail("cohesion",
                 "unknown cohesion \"" + name + "\" (second_action_distance or unbounded)");
          }
          continue;
        }
        const ParamInfo* field = nullptr;
        for (const ParamInfo& f : kParams) {
          if (key == f.key) field = &f;
        }
        if (!field) {
          std::string keys;  // every key the file may hold, from the one table
          for (const ParamInfo& f : kParams) keys += std::string(f.key) + ", ";
          fail(key, "not a parameter (one of " + keys + "cohesion)");
        }
        change.values.emplace_back(field->member, number(value, key));
      }
    }
    out = std::move(change);
    return true;
  } catch (const FieldError& e) {
    error = path + ": " + e.what();
  } catch (const std::exception& e) {
    error = path + ": cannot read the parameters: " + e.what();
  }
  return false;
}

std::string missingUnderlay(const std::string& paintingPath, const SheetSettings& sheet) {
  if (sheet.underlay.empty() || sheet.picture) return {};
  const std::string image = resolveUnderlay(paintingPath, sheet.underlay);
  std::error_code ignored;
  if (std::filesystem::is_regular_file(image, ignored)) return {};
  return "the image \"" + sheet.underlay + "\" is not there (looked for " + image + ")";
}

bool loadDocument(const std::string& path, Document& out, std::string& error,
                  std::string* warning) {
  Document d;
  if (!readPaintingFile(path, d, error)) return false;
  if (warning) {
    const std::string missing = missingUnderlay(path, d.sheet);
    *warning = missing.empty() ? std::string() : path + ": sheet.underlay: " + missing;
  }
  out = std::move(d);
  return true;
}

std::string resolveUnderlay(const std::string& paintingPath, const std::string& underlay) {
  const std::filesystem::path image(underlay);
  if (image.is_absolute() || underlay.empty()) return underlay;
  return (std::filesystem::path(paintingPath).parent_path() / image).lexically_normal().string();
}

bool underlayOutsideFolder(const std::string& paintingPath, const std::string& underlay) {
  namespace fs = std::filesystem;
  if (underlay.empty()) return false;
  std::error_code ignored;
  // weakly_canonical follows links (stat, readlink: nothing is opened) as far as they exist.
  const fs::path folder =
      fs::weakly_canonical(fs::absolute(paintingPath, ignored).parent_path(), ignored);
  const fs::path picture =
      fs::weakly_canonical(fs::absolute(resolveUnderlay(paintingPath, underlay), ignored), ignored);
  const fs::path relative = picture.lexically_relative(folder);
  return relative.empty() || *relative.begin() == "..";
}

std::string underlayPathFor(const std::string& paintingPath, const std::string& picture) {
  namespace fs = std::filesystem;
  std::error_code ignored;
  const fs::path absolute = fs::absolute(picture, ignored).lexically_normal();
  if (paintingPath.empty()) return absolute.string();
  const fs::path folder = fs::absolute(paintingPath, ignored).parent_path().lexically_normal();
  const fs::path relative = absolute.lexically_relative(folder);
  if (relative.empty() || *relative.begin() == "..") return absolute.string();
  return relative.string();
}

void appendParams(std::string& out, const Params& p) {
  out += '{';
  bool first = true;
  auto field = [&](const ParamInfo& f) {
    out += first ? "\"" : ", \"";
    first = false;
    out += f.key;
    out += "\": ";
    appendNumber(out, p.*f.member);
  };
  for (const ParamInfo& f : kParams)
    if (f.group == ParamGroup::Method) field(f);
  out += ", \"cohesion\": ";
  appendString(out, cohesionName(p.cohesion));
  for (const ParamInfo& f : kParams) {
    if ((f.group == ParamGroup::Inks && p.*f.member != 0) ||
        (f.group == ParamGroup::Tilt && tiltActs(p)))
      field(f);
  }
  out += '}';
}

// `"name": [v0,v1,...]`, the `count` values each written by write(i).
template <class Write>
void appendArray(std::string& out, const char* name, std::size_t count, Write write) {
  out += '"';
  out += name;
  out += "\": [";
  for (std::size_t i = 0; i < count; ++i) {
    if (i) out += ',';
    write(i);
  }
  out += ']';
}

void appendParticles(std::string& out, const Particles& w, const char* indent,
                     const char* closing) {
  out += "{";
  out += indent;
  appendArray(out, "x", w.size(), [&](std::size_t i) { appendNumber(out, w.position[i].x()); });
  out += ",";
  out += indent;
  appendArray(out, "y", w.size(), [&](std::size_t i) { appendNumber(out, w.position[i].y()); });
  out += ",";
  out += indent;
  appendArray(out, "region", w.size(), [&](std::size_t i) { out += std::to_string(w.region[i]); });
  if (anyPigment(w)) {
    out += ',';
    out += indent;
    appendPigment(out, w.pigment);
  }
  if (!w.stain.untouched()) {
    const Stain& stain = w.stain;
    out += ',';
    out += indent;
    out += "\"stain\": {\"drying_steps\": " + std::to_string(stain.dryingSteps) + ", ";
    appendArray(out, "x", stain.size(),
                [&](std::size_t i) { appendNumber(out, stain.position[i].x()); });
    out += ", ";
    appendArray(out, "y", stain.size(),
                [&](std::size_t i) { appendNumber(out, stain.position[i].y()); });
    out += ", ";
    appendPigment(out, stain.pigment);
    out += '}';
  }
  out += closing;
  out += "}";
}

void appendPigment(std::string& out, const std::vector<Pigment>& inks) {
  appendArray(out, "pigment", 3 * inks.size(),
              [&](std::size_t k) { appendNumber(out, inks[k / 3][static_cast<int>(k % 3)]); });
}

// The needle's rules the painting's pulls were made by, in one pass over its history:
// element r for NeedleRule r.
std::array<bool, 3> needleRulesUsed(const Document& document) {
  std::array<bool, 3> used{};
  for (const HistoryEvent& e : document.history.events)
    for (const BrushSample& b : e.brushes)
      if (b.mode == BrushMode::Pull) used[static_cast<std::size_t>(b.needle)] = true;
  return used;
}

// True when the painting needs version 7: the card tilted anywhere in it (its parameters,
// its history's), or a pull by the needle's rule of version 7 (`rules`: needleRulesUsed).
bool usesVersion7(const Document& document, const std::array<bool, 3>& rules) {
  const PaintingHistory& h = document.history;
  return tiltActs(document.painting.params) || tiltActs(h.start.params) ||
         rules[static_cast<std::size_t>(NeedleRule::Version7)] ||
         std::any_of(h.events.begin(), h.events.end(), [](const HistoryEvent& e) {
           return e.kind == HistoryEventKind::Params && tiltActs(e.params);
         });
}

bool usesInks(const Document& document) {
  auto inked = [](const Particles& w) { return anyPigment(w) || !w.stain.untouched(); };
  auto rates = [](const Params& p) { return p.bleed != 0 || p.drying != 0; };
  const PaintingHistory& h = document.history;
  if (inked(document.painting.water) || rates(document.painting.params) || inked(h.start.water) ||
      rates(h.start.params))
    return true;
  return std::any_of(h.events.begin(), h.events.end(), [&](const HistoryEvent& e) {
    return e.kind == HistoryEventKind::DryAll ||
           (e.kind == HistoryEventKind::Params && rates(e.params)) ||
           (e.kind == HistoryEventKind::AddWater && inked(*e.water)) ||
           std::any_of(e.brushes.begin(), e.brushes.end(),
                       [](const BrushSample& b) { return !isClear(b.pigment); });
  });
}

std::string serializeDocument(const Document& document, const std::string& extraFields) {
  const Painting& painting = document.painting;
  std::string out;
  out.reserve(128 + painting.water.size() * kFileBytesPerParticle);
  out += "{\n  \"format\": \"waterpaint\",\n  \"version\": ";
  // The oldest version that holds the painting, so that it opens in every Waterpaint that
  // can read it: 8 with the needle's pulls by today's rule, 7 with the card tilted or pulls
  // by version 7's, 6 with inks, stains, bleed or drying, 5 with the needle's pulls, a
  // symmetry, or the dropper or the needle as the brush's tool, 4 with a picture carried
  // inside, else 3.
  const std::array<bool, 3> rules = needleRulesUsed(document);
  const bool pulls = rules[0] || rules[1] || rules[2];
  const bool newTools = document.brush.symmetry.kind != Symmetry::Kind::None ||
                        document.brush.tool == Tool::Dropper || document.brush.tool == Tool::Needle;
  out += std::to_string(rules[static_cast<std::size_t>(NeedleRule::Version8)] ? 8
                        : usesVersion7(document, rules)                       ? 7
                        : usesInks(document)                                  ? 6
                        : pulls || newTools                                   ? 5
                        : document.sheet.picture                              ? 4
                                                                              : 3);
  out += ",\n  \"canvas\": {\"width\": " + std::to_string(painting.canvas.width) +
         ", \"height\": " + std::to_string(painting.canvas.height) + "},\n  \"params\": ";
  appendParams(out, painting.params);
  out += ",\n  \"step\": " + std::to_string(painting.step);
  writeSection(out, "sheet", document.sheet);
  writeSection(out, "render", document.render);
  writeSection(out, "brush", document.brush);
  writeSection(out, "view", document.view);
  if (const PictureRef& picture = document.sheet.picture) {
    out += ",\n  \"picture\": {\"type\": \"" + picture->type + "\", \"fnv1a64\": \"" +
           hashText(picture->hash) + "\", \"base64\": \"";
    appendBase64(out, picture->bytes);
    out += "\"}";
  }
  if (document.brush.symmetry.kind != Symmetry::Kind::None)
    out += ",\n  \"symmetry\": " + symmetryJson(document.brush.symmetry);
  if (!extraFields.empty()) out += ",\n  " + extraFields;
  if (!document.history.events.empty()) {
    out += ",\n  \"history\": ";
    appendHistory(out, document.history);
  }
  out += ",\n  \"particles\": ";
  appendParticles(out, painting.water, "\n    ", "\n  ");
  out += "\n}\n";
  return out;
}

bool saveDocument(const std::string& path, const Document& document, std::string& error) {
  const Painting& painting = document.painting;
  for (std::size_t i = 0; i < painting.water.size(); ++i) {
    const Vec2& q = painting.water.position[i];
    if (!std::isfinite(q.x()) || !std::isfinite(q.y())) {
      error = "cannot save: particle " + std::to_string(i) + " has a position that is not finite";
      return false;
    }
  }
  // A history that would not read back is refused rather than written: the file must open.
  if (!document.history.events.empty()) {
    std::string problem = checkHistory(document.history);
    if (problem.empty() && historyEndStep(document.history) != painting.step) {
      problem = "it does not end at the painting's step";
    }
    if (problem.empty()) {
      for (const HistoryEvent& e : document.history.events) {
        for (const BrushSample& b : e.brushes) {
          if (!(std::abs(b.center.x()) <= kMaxCanvasCoordinate &&
                std::abs(b.center.y()) <= kMaxCanvasCoordinate &&
                b.radius <= kMaxCanvasCoordinate)) {
            problem = "a brush lies out of range";
          }
        }
      }
    }
    if (!problem.empty()) {
      error = "cannot save: the painting's history: " + problem;
      return false;
    }
  }
  return writeFileAtomically(path, serializeDocument(document), error);
}

}  // namespace wp
