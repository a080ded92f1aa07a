// The painting reader for formats of this library that are a painting file with members of
// their own (recovery files; serializeDocument's `extraFields` writes them). Internal to
// waterpaint_io, whose nlohmann-json is private: other code includes painting_file.h.
#pragma once

#include "io/document.h"
#include "io/json_fields.h"

#include <functional>
#include <string>

namespace wp {

// Reads and parses the file at `path` once: the painting into `out`, and `more`, when given,
// reads the format's own members from the same parse (a json_fields::FieldError it throws
// refuses the file like any other). As loadDocument, without its underlay check. On failure
// returns false with a message that starts with the path, and leaves `out` untouched.
bool readPaintingFile(const std::string& path, Document& out, std::string& error,
                      const std::function<void(const json_fields::Json& root)>& more = {});

}  // namespace wp
