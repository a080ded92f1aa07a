#include "io/internal/symmetry_json.h"

#include "model/limits.h"

#include <cmath>

namespace wp {

using namespace json_fields;

Symmetry readSymmetry(const Json& object, const std::string& path) {
  if (!object.is_object()) fail(path, std::string("must be an object, not ") + typeName(object));
  Symmetry s;
  const std::string kind = stringField(object, path, "kind");
  const Json& center = arrayField(object, path, "center");
  if (center.size() != 2) fail(join(path, "center"), "must be [x, y]");
  for (std::size_t c = 0; c < 2; ++c) {
    const double v = number(center[c], at(join(path, "center"), c));
    if (!(std::abs(v) <= kMaxCanvasCoordinate))
      fail(at(join(path, "center"), c), "coordinate out of range (at most 1e9 from the origin)");
    s.center[static_cast<Eigen::Index>(c)] = v;
  }
  if (kind == "mirror") {
    s.kind = Symmetry::Kind::Mirror;
    const std::string axes = stringField(object, path, "axes");
    if (axes == "vertical") {
      s.axes = Symmetry::Axes::Vertical;
    } else if (axes == "horizontal") {
      s.axes = Symmetry::Axes::Horizontal;
    } else if (axes == "both") {
      s.axes = Symmetry::Axes::Both;
    } else {
      fail(join(path, "axes"), "unknown axes \"" + axes + "\" (vertical, horizontal or both)");
    }
  } else if (kind == "radial") {
    s.kind = Symmetry::Kind::Radial;
    s.folds =
        static_cast<int>(integerField(object, path, "folds", kMinSymmetryFolds, kMaxSymmetryFolds));
    if (object.contains("mirror")) {
      if (!object["mirror"].is_boolean()) fail(join(path, "mirror"), "must be true or false");
      s.mirror = object["mirror"].get<bool>();
    }
  } else {
    fail(join(path, "kind"), "unknown symmetry \"" + kind + "\" (mirror or radial)");
  }
  return s;
}

std::string symmetryJson(const Symmetry& s) {
  Json j;
  j["center"] = {s.center.x(), s.center.y()};
  if (s.kind == Symmetry::Kind::Mirror) {
    j["kind"] = "mirror";
    j["axes"] = s.axes == Symmetry::Axes::Vertical     ? "vertical"
                : s.axes == Symmetry::Axes::Horizontal ? "horizontal"
                                                       : "both";
  } else {
    j["kind"] = "radial";
    j["folds"] = s.folds;
    j["mirror"] = s.mirror;
  }
  return j.dump();
}

}  // namespace wp
