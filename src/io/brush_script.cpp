#include "io/brush_script.h"

#include "io/atomic_file.h"
#include "json_fields.h"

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

namespace {

using namespace json_fields;

BrushScript readScript(const Json& root) {
  const Json& samples = arrayField(root, "", "samples");
  // Samples usually come in step order; collect, then sort stably in one pass.
  std::vector<std::pair<std::uint64_t, BrushSample>> list;
  list.reserve(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const std::string path = at("samples", i);
    const Json& s = samples[i];
    BrushSample b;
    const std::uint64_t step = static_cast<std::uint64_t>(
        integerField(s, path, "step", 0, std::numeric_limits<std::int64_t>::max()));
    b.center = Vec2(numberField(s, path, "x"), numberField(s, path, "y"));
    const std::string mode = stringField(s, path, "mode");
    const auto parsed = parseBrushMode(mode);
    if (!parsed) fail(join(path, "mode"), "unknown mode \"" + mode + "\" (push, paint or erase)");
    b.mode = *parsed;
    // Painting releases one particle at the centre and needs no radius: a paint sample's
    // radius, when given, must be a number (the file is malformed otherwise) and is then
    // ignored, 0 or any other value (README, "The command line"), as brushes are saved
    // from the app with whatever radius the brush had.
    if (b.mode != BrushMode::Paint) {
      b.radius = numberField(s, path, "radius");
      if (!(b.radius > 0)) fail(join(path, "radius"), "must be greater than 0");
    } else if (s.contains("radius")) {
      numberField(s, path, "radius");
    }
    if (!(std::abs(b.center.x()) <= 1e9) || !(std::abs(b.center.y()) <= 1e9) ||
        !(b.radius <= 1e9)) {
      fail(path, "x, y and radius must be at most 1e9 in size");
    }
    list.emplace_back(step, b);
  }
  std::stable_sort(list.begin(), list.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  BrushScript script;
  for (const auto& [step, b] : list) script.add(step, b);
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
