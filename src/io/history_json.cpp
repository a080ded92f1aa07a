// The history section of a painting file (format version 3):
//   "history": {
//     "start": {"step": 0, "params": {...}, "particles": {"x": [], "y": [], "region": []}},
//     "events": [
//       {"step": 0, "steps": 35},                    35 steps, no brush
//       {"step": 35, "brushes": [{"mode": "paint", "radius": 12, "xy": [100, 80, 104, 80]}]},
//                                                    (+ "pigment": [r, g, b] for inked paint)
//       {"step": 36, "edit": [...]},                 brushes while paused, no time passes
//       {"step": 36, "params": {...}},               the parameters from here on
//       {"step": 36, "add_water": {"x": [], "y": [], "region": []}},
//       {"step": 40, "dry": "all"}                 Dry now (version 6)
//     ]}
// One event a line. Brushes come in groups of one mode and radius, their centres as x, y
// pairs, so that a long evening of painting stays a few MB. Runs of steps without a brush
// are one event. docs/file-format.md documents every field.
#include "io/internal/json_fields.h"
#include "io/internal/painting_file_json.h"
#include "io/painting_file.h"

#include <cmath>
#include <limits>

namespace wp {
namespace {

using namespace json_fields;

constexpr std::int64_t kMaxStep = std::numeric_limits<std::int64_t>::max();

std::vector<BrushSample> readBrushes(const Json& groups, const std::string& path,
                                     std::int64_t version) {
  if (!groups.is_array()) fail(path, std::string("must be an array, not ") + typeName(groups));
  std::vector<BrushSample> brushes;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const Json& group = groups[g];
    const std::string here = at(path, g);
    const std::string modeName = stringField(group, here, "mode");
    const auto mode = parseBrushMode(modeName);
    if (!mode)
      fail(join(here, "mode"), "unknown mode \"" + modeName + "\" (push, paint, erase or pull)");
    const double radius = numberField(group, here, "radius");
    if (!(radius > 0 && radius <= kMaxCanvasCoordinate)) {
      fail(join(here, "radius"), "must be greater than 0 and at most 1e9");
    }
    const Json& xy = arrayField(group, here, "xy");
    const std::string xyPath = join(here, "xy");
    if (xy.size() % 2 != 0) fail(xyPath, "must hold x, y pairs, but has an odd length");
    if (xy.size() / 2 > kMaxParticles) fail(xyPath, "too many brush samples");
    // A pull's motions (version 5), one dx, dy pair for each centre.
    const Json* dxy = nullptr;
    const std::string dxyPath = join(here, "dxy");
    if (*mode == BrushMode::Pull) {
      dxy = &arrayField(group, here, "dxy");
      if (dxy->size() != xy.size()) fail(dxyPath, "must hold one dx, dy pair for each x, y pair");
    }
    auto coordinate = [](const Json& list, const std::string& listPath, std::size_t k) {
      const double v = number(list[k], at(listPath, k));
      if (!(std::abs(v) <= kMaxCanvasCoordinate))
        fail(at(listPath, k), "coordinate out of range (at most 1e9 from the origin)");
      return v;
    };
    // The needle's rule (NeedleRule): a pull is by its file version's rule, unless its group
    // names an older one: "gather": false, the rule before version 7, or "needle_rule": 7
    // (written on every pull by version 7's rule: a version-7 file's builds skip it).
    NeedleRule needle = version >= 8   ? NeedleRule::Version8
                        : version >= 7 ? NeedleRule::Version7
                                       : NeedleRule::Version5;
    if (!dxy) needle = BrushSample{}.needle;  // (a pull's alone: others keep the default)
    if (dxy && version >= 7 && group.contains("gather")) {
      if (!group["gather"].is_boolean()) fail(join(here, "gather"), "must be true or false");
      if (!group["gather"].get<bool>()) needle = NeedleRule::Version5;
    }
    if (dxy && version >= 7 && group.contains("needle_rule")) {
      if (group["needle_rule"] != 7) fail(join(here, "needle_rule"), "must be 7 (or left out)");
      needle = NeedleRule::Version7;
    }
    // The ink of painted water (version 6), one for the group; clear when absent.
    const Pigment ink = readPigment(group, here, 1, kMaxPigment).front();
    for (std::size_t i = 0; i < xy.size(); i += 2) {
      BrushSample b;
      b.mode = *mode;
      b.pigment = ink;
      b.radius = radius;
      b.center = Vec2(coordinate(xy, xyPath, i), coordinate(xy, xyPath, i + 1));
      if (dxy) b.motion = Vec2(coordinate(*dxy, dxyPath, i), coordinate(*dxy, dxyPath, i + 1));
      b.needle = needle;
      brushes.push_back(b);
    }
  }
  return brushes;
}

HistoryEvent readEvent(const Json& j, const std::string& path, std::int64_t version) {
  if (!j.is_object()) fail(path, std::string("must be an object, not ") + typeName(j));
  HistoryEvent e;
  e.step = static_cast<std::uint64_t>(integerField(j, path, "step", 0, kMaxStep));
  if (j.contains("steps")) {
    e.kind = HistoryEventKind::Steps;
    e.count = static_cast<std::uint64_t>(integerField(j, path, "steps", 1, kMaxStep));
  } else if (j.contains("brushes")) {
    e.kind = HistoryEventKind::Step;
    e.brushes = readBrushes(j["brushes"], join(path, "brushes"), version);
  } else if (j.contains("edit")) {
    e.kind = HistoryEventKind::Edit;
    e.brushes = readBrushes(j["edit"], join(path, "edit"), version);
    if (e.brushes.empty()) fail(join(path, "edit"), "an edit needs at least one brush");
  } else if (j.contains("params")) {
    e.kind = HistoryEventKind::Params;
    e.params = readParams(j, path, version);
  } else if (j.contains("add_water")) {
    e.kind = HistoryEventKind::AddWater;
    e.water = std::make_shared<const Particles>(readParticles(j, path, "add_water"));
  } else if (j.contains("dry")) {
    if (j["dry"] != "all") fail(join(path, "dry"), "must be \"all\"");
    e.kind = HistoryEventKind::DryAll;
  } else {
    fail(path, "an unknown event (it has none of steps, brushes, edit, params, add_water, dry)");
  }
  return e;
}

void appendBrushes(std::string& out, const std::vector<BrushSample>& brushes) {
  out += '[';
  std::size_t i = 0;
  while (i < brushes.size()) {
    // One group: the samples from i on with the same mode and radius.
    const BrushSample& first = brushes[i];
    if (i) out += ", ";
    out += "{\"mode\": \"";
    out += brushModeName(first.mode);
    out += "\", \"radius\": ";
    appendNumber(out, first.radius);
    out += ", \"xy\": [";
    std::size_t k = i;
    for (;
         k < brushes.size() && brushes[k].mode == first.mode && brushes[k].radius == first.radius &&
         (brushes[k].pigment == first.pigment).all() && brushes[k].needle == first.needle;
         ++k) {
      if (k != i) out += ',';
      appendNumber(out, brushes[k].center.x());
      out += ',';
      appendNumber(out, brushes[k].center.y());
    }
    out += ']';
    if (first.mode == BrushMode::Pull) {
      out += ", \"dxy\": [";
      for (std::size_t m = i; m < k; ++m) {
        if (m != i) out += ',';
        appendNumber(out, brushes[m].motion.x());
        out += ',';
        appendNumber(out, brushes[m].motion.y());
      }
      out += ']';
      if (first.needle == NeedleRule::Version5) out += ", \"gather\": false";  // before 7
      if (first.needle == NeedleRule::Version7) out += ", \"needle_rule\": 7";
    }
    if (!isClear(first.pigment)) {
      out += ", ";
      appendPigment(out, {first.pigment});
    }
    out += '}';
    i = k;
  }
  out += ']';
}

bool brushless(const HistoryEvent& e) {
  return e.kind == HistoryEventKind::Steps ||
         (e.kind == HistoryEventKind::Step && e.brushes.empty());
}

}  // namespace

PaintingHistory readHistory(const Json& root, const Painting& painting, std::int64_t version) {
  const auto it = root.find("history");
  if (it == root.end()) return historyStartingAt(painting.water, painting.params, painting.step);
  const Json& h = *it;
  if (!h.is_object()) fail("history", std::string("must be an object, not ") + typeName(h));
  PaintingHistory history;
  const Json& start = objectField(h, "history", "start");
  history.start.step =
      static_cast<std::uint64_t>(integerField(start, "history.start", "step", 0, kMaxStep));
  history.start.params = readParams(start, "history.start", version);
  history.start.water = readParticles(start, "history.start", "particles");
  const Json& events = arrayField(h, "history", "events");
  history.events.reserve(events.size());
  for (std::size_t i = 0; i < events.size(); ++i) {
    history.events.push_back(readEvent(events[i], at("history.events", i), version));
  }
  if (const std::string problem = checkHistory(history); !problem.empty()) {
    fail("history", problem);
  }
  const std::uint64_t end = historyEndStep(history);
  if (end != painting.step) {
    fail("history", "it ends at step " + std::to_string(end) + " but the painting is at step " +
                        std::to_string(painting.step));
  }
  return history;
}

void appendHistory(std::string& out, const PaintingHistory& history) {
  out += "{\n    \"start\": {\"step\": " + std::to_string(history.start.step) + ", \"params\": ";
  appendParams(out, history.start.params);
  out += ", \"particles\": ";
  appendParticles(out, history.start.water, " ", " ");
  out += "},\n    \"events\": [";
  const std::vector<HistoryEvent>& events = history.events;
  bool first = true;
  for (std::size_t i = 0; i < events.size();) {
    const HistoryEvent& e = events[i];
    out += first ? "\n      " : ",\n      ";
    first = false;
    out += "{\"step\": " + std::to_string(e.step);
    if (brushless(e)) {
      // A run of steps without a brush, however it was recorded (one event a step live).
      std::uint64_t count = 0;
      for (; i < events.size() && brushless(events[i]); ++i) {
        count += events[i].kind == HistoryEventKind::Steps ? events[i].count : 1;
      }
      out += ", \"steps\": " + std::to_string(count) + "}";
      continue;
    }
    switch (e.kind) {
      case HistoryEventKind::Step:
        out += ", \"brushes\": ";
        appendBrushes(out, e.brushes);
        break;
      case HistoryEventKind::Edit:
        out += ", \"edit\": ";
        appendBrushes(out, e.brushes);
        break;
      case HistoryEventKind::Params:
        out += ", \"params\": ";
        appendParams(out, e.params);
        break;
      case HistoryEventKind::AddWater:
        out += ", \"add_water\": ";
        appendParticles(out, *e.water, " ", " ");
        break;
      case HistoryEventKind::DryAll: out += ", \"dry\": \"all\""; break;
      case HistoryEventKind::Steps: break;  // written above
    }
    out += '}';
    ++i;
  }
  out += "\n    ]\n  }";
}

}  // namespace wp
