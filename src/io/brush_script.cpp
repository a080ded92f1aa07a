#include "io/brush_script.h"

#include "io/atomic_file.h"
#include "io/internal/json_fields.h"
#include "io/internal/symmetry_json.h"
#include "model/ink.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace wp {

void BrushScript::add(std::uint64_t step, const BrushSample& sample) {
  // Insert after every sample of the same step, so list order is kept within a step.
  const auto pos = std::upper_bound(steps_.begin(), steps_.end(), step);
  const auto index = pos - steps_.begin();
  steps_.insert(pos, step);
  brushes_.insert(brushes_.begin() + index, sample);
}

std::span<const BrushSample> BrushScript::at(std::uint64_t step) const {
  const auto [lo, hi] = std::equal_range(steps_.begin(), steps_.end(), step);
  return {brushes_.data() + (lo - steps_.begin()), static_cast<std::size_t>(hi - lo)};
}

void BrushScript::setTilts(std::vector<Tilt> tilts) {
  // By step, and of those at one step the last given: sorted stably, then the last of each
  // run of equal steps kept.
  std::stable_sort(tilts.begin(), tilts.end(),
                   [](const Tilt& a, const Tilt& b) { return a.step < b.step; });
  tilts_.clear();
  for (std::size_t i = 0; i < tilts.size(); ++i)
    if (i + 1 == tilts.size() || tilts[i + 1].step != tilts[i].step) tilts_.push_back(tilts[i]);
}

const BrushScript::Tilt* BrushScript::tiltAt(std::uint64_t step) const {
  const auto pos = std::lower_bound(tilts_.begin(), tilts_.end(), step,
                                    [](const Tilt& t, std::uint64_t s) { return t.step < s; });
  return pos != tilts_.end() && pos->step == step ? &*pos : nullptr;
}

namespace {

using namespace json_fields;

// A "tilt" sample: the card's tilt from this step on (no brush, no place).
BrushScript::Tilt readTilt(const Json& s, const std::string& path, std::uint64_t step) {
  BrushScript::Tilt tilt{step, numberField(s, path, "angle"), numberField(s, path, "direction")};
  if (!(tilt.angle >= 0 && tilt.angle <= kMaxTilt))
    fail(join(path, "angle"), "must be from 0 to 60 degrees");
  if (!std::isfinite(tilt.direction))
    fail(join(path, "direction"), "must be a finite number of degrees");
  return tilt;
}

// The ink of the water a paint or drop sample lays: "#RRGGBB", as it looks at a usual
// drop's thickness (model/ink.h); clear water without it.
Pigment readInk(const Json& s, const std::string& path, const std::string& mode) {
  if (!s.contains("color")) return Pigment::Zero();
  if (mode != "paint" && mode != "drop")
    fail(join(path, "color"), "only paint and drop samples lay water of a colour");
  const Json& c = s["color"];
  const auto colour = c.is_string() ? parseHexColour(c.get<std::string>()) : std::nullopt;
  if (!colour) fail(join(path, "color"), "must be a colour written \"#RRGGBB\"");
  return inkOfColour(*colour);
}

// A drop: `particles` paint samples laid as the dropper lays them (sim/brush.h,
// dropPoints: within 0.4 d2 of the default parameters, 2.4 units), or, with `spacing`,
// spread over the disc that many points that far apart cover.
void readDrop(const Json& s, const std::string& path, const Vec2& center, const Pigment& ink,
              std::vector<BrushSample>& out) {
  const auto count = static_cast<std::size_t>(
      integerField(s, path, "particles", 1, static_cast<std::int64_t>(kMaxDropParticles)));
  double spacing = 4;
  std::vector<Vec2> points = dropPoints(center, count, Params{});
  if (s.contains("spacing")) {
    spacing = numberField(s, path, "spacing");
    if (!(spacing > 0 && spacing <= 1000)) fail(join(path, "spacing"), "must be from 0 to 1000");
    points = discPoints(center, count, dropRadius(count, spacing));
  }
  for (const Vec2& p : points)
    out.push_back(BrushSample{p, spacing, BrushMode::Paint, Vec2::Zero(), ink});
}

// A push, paint, erase or pull sample at `center`.
BrushSample readBrush(const Json& s, const std::string& path, const std::string& mode,
                      const Vec2& center, const Pigment& ink) {
  BrushSample b;
  b.center = center;
  const auto parsed = parseBrushMode(mode);
  if (!parsed)
    fail(join(path, "mode"),
         "unknown mode \"" + mode + "\" (push, paint, erase, pull, drop or tilt)");
  b.mode = *parsed;
  // Painting releases one particle at the centre and needs no radius: a paint sample's
  // radius, when given, must be a number (the file is malformed otherwise) and is then
  // ignored, 0 or any other value (README, "The command line"), as brushes are saved from
  // the app with whatever radius the brush had.
  if (b.mode != BrushMode::Paint) {
    b.radius = numberField(s, path, "radius");
    if (!(b.radius > 0)) fail(join(path, "radius"), "must be greater than 0");
    if (!(b.radius <= 1e9)) fail(join(path, "radius"), "must be at most 1e9");
  } else if (s.contains("radius")) {
    numberField(s, path, "radius");
  }
  if (b.mode == BrushMode::Pull) {  // the needle's move: dx and dy, both needed
    b.motion = Vec2(numberField(s, path, "dx"), numberField(s, path, "dy"));
    if (!(std::abs(b.motion.x()) <= 1e9) || !(std::abs(b.motion.y()) <= 1e9))
      fail(path, "dx and dy must be at most 1e9 in size");
  }
  b.pigment = ink;
  return b;
}

BrushScript readScript(const Json& root) {
  const Json& samples = arrayField(root, "", "samples");
  // Every sample is applied at its symmetric positions too, in a fixed order, the sample
  // itself first (sim/brush.h, appendSymmetric).
  const Symmetry symmetry =
      root.contains("symmetry") ? readSymmetry(root["symmetry"], "symmetry") : Symmetry{};
  // Samples usually come in step order; collect, then sort stably in one pass.
  std::vector<std::pair<std::uint64_t, BrushSample>> list;
  list.reserve(samples.size());
  std::vector<BrushScript::Tilt> tilts;
  std::vector<BrushSample> expanded, copies;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const std::string path = at("samples", i);
    const Json& s = samples[i];
    const std::uint64_t step = static_cast<std::uint64_t>(
        integerField(s, path, "step", 0, std::numeric_limits<std::int64_t>::max()));
    const std::string mode = stringField(s, path, "mode");
    if (mode == "tilt") {
      tilts.push_back(readTilt(s, path, step));
      continue;
    }
    const Vec2 center(numberField(s, path, "x"), numberField(s, path, "y"));
    if (!(std::abs(center.x()) <= 1e9) || !(std::abs(center.y()) <= 1e9))
      fail(path, "x and y must be at most 1e9 in size");
    const Pigment ink = readInk(s, path, mode);
    expanded.clear();
    if (mode == "drop")
      readDrop(s, path, center, ink, expanded);
    else
      expanded.push_back(readBrush(s, path, mode, center, ink));
    for (const BrushSample& e : expanded) {
      copies.clear();
      appendSymmetric(e, symmetry, copies);
      for (const BrushSample& c : copies) list.emplace_back(step, c);
    }
  }
  std::stable_sort(list.begin(), list.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  BrushScript script;
  for (const auto& [step, b] : list) script.add(step, b);
  script.setTilts(std::move(tilts));
  return script;
}

}  // namespace

bool parseBrushScript(std::string_view text, BrushScript& out, std::string& error) {
  try {
    out = readScript(parse(text));
    return true;
  } catch (const FieldError& e) {
    error = e.what();
  } catch (const std::exception& e) {
    error = std::string("cannot read the brush script: ") + e.what();
  }
  return false;
}

bool loadBrushScript(const std::string& path, BrushScript& out, std::string& error) {
  std::string text;
  if (!readFile(path, kMaxBrushScriptBytes, text, error)) return false;
  if (!parseBrushScript(text, out, error)) {
    error = path + ": " + error;
    return false;
  }
  return true;
}

}  // namespace wp
