// The symmetry object, one shape in painting files (top-level "symmetry", version 5) and
// in brush scripts:
//   {"kind": "mirror", "axes": "vertical"|"horizontal"|"both", "center": [x, y]}
//   {"kind": "radial", "folds": 2..12, "mirror": false, "center": [x, y]}
// Internal to waterpaint_io.
#pragma once

#include "io/internal/json_fields.h"
#include "sim/brush.h"

#include <string>

namespace wp {

// Reads `object` (at `path`), naming the field that is wrong.
Symmetry readSymmetry(const json_fields::Json& object, const std::string& path);
// The object's JSON text, for a symmetry whose kind is not None.
std::string symmetryJson(const Symmetry& symmetry);

}  // namespace wp
