// The painting reader for formats of this library that are a painting file with members of
// their own (recovery files; serializeDocument's `extraFields` writes them), and the pieces
// of the painting format that its history section (history_json.cpp) uses again. Internal
// to waterpaint_io, whose nlohmann-json is private: other code includes painting_file.h.
#pragma once

#include "io/internal/json_fields.h"
#include "model/document.h"

#include <cstdint>
#include <functional>
#include <string>

namespace wp {

// Reads and parses the file at `path` once: the painting into `out`, and `more`, when given,
// reads the format's own members from the same parse (a json_fields::FieldError it throws
// refuses the file like any other). As loadDocument, without its underlay check. On failure
// returns false with a message that starts with the path, and leaves `out` untouched.
bool readPaintingFile(const std::string& path, Document& out, std::string& error,
                      const std::function<void(const json_fields::Json& root)>& more = {});

// `parent.params` and `parent.<key>` (x, y and region arrays, and from version 6 pigment
// and a stain); they throw
// json_fields::FieldError naming the field. Regions come out canonical.
Params readParams(const json_fields::Json& parent, const std::string& parentPath,
                  std::int64_t version);
Particles readParticles(const json_fields::Json& parent, const std::string& parentPath,
                        const char* key);
// `object.pigment`, 3 numbers from 0 to `most` for each of `count` particles, or all clear
// when absent.
std::vector<Pigment> readPigment(const json_fields::Json& object, const std::string& objectPath,
                                 std::size_t count, double most);
void appendParams(std::string& out, const Params& params);
// "pigment": [r, g, b, r, g, b, ...]
void appendPigment(std::string& out, const std::vector<Pigment>& inks);
// Whether the painting needs format version 6: inks, a stain, bleed, drying or Dry now.
bool usesInks(const Document& document);
// {x, y, region, pigment when any is inked, stain when there is one}, each after `indent` (e.g. "\n
// "), the brace after `closing`.
void appendParticles(std::string& out, const Particles& water, const char* indent,
                     const char* closing);

// The history section (history_json.cpp). A file without one starts its history at its
// painting. The history read must replay to the painting's step (checkHistory too).
PaintingHistory readHistory(const json_fields::Json& root, const Painting& painting,
                            std::int64_t version);
void appendHistory(std::string& out, const PaintingHistory& history);

}  // namespace wp
