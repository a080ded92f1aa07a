// Painting files, format "waterpaint" version 3 (versions 1 and 2 still read): JSON, numbers
// written so that they read back bit for bit. docs/file-format.md documents every field.
#pragma once

#include "model/document.h"
#include "model/limits.h"

#include <cstddef>
#include <string>
#include <string_view>

namespace wp {

// Version 2 added params.cohesion; a version-1 file opens with unbounded cohesion.
// Version 3 added the history; a file without one starts its history at its water.
// Version 4 added the picture a painting carries (sheet.picture), and is written only for a
// painting that carries one: every other file is still version 3.
// Version 5 added the needle's pulls and symmetry. Version 6 added inks: particles'
// pigment, the stain, params' bleed and drying, brushes' pigment and Dry now; it is written
// only for a painting that has any of them. Version 7 added the card's tilt (params' tilt
// and tilt_direction), written only for a painting whose card was ever tilted, and the
// needle's rule that gathers. Version 8 changed the needle's rule again (NeedleRule): the
// version of a painting whose needle drew by it.
inline constexpr int kPaintingFormatVersion = 8;

// A file larger than this is refused before it is parsed: the text and nlohmann-json's
// tree of it take several times its size in memory. The painting's own limits (particles,
// canvas side, coordinates) are in model/limits.h; a file beyond them is refused too.
inline constexpr std::size_t kMaxPaintingFileBytes = std::size_t{1} << 30;  // 1 GiB
// About what one particle takes in a painting's text (serializeDocument): its x, y and
// region written out. For reserving the text, and for telling a large save beforehand.
inline constexpr std::size_t kFileBytesPerParticle = 48;

// Parses a painting file. On failure returns false, says what is wrong and where (a field
// path such as `particles.x[12]`), and leaves `out` untouched. Regions come out canonical
// (0, 1, 2, ... in order of first particle): the file's ID values carry no meaning.
// Settings sections (sheet, render, brush, view) and their fields are optional: what is
// missing keeps its default. Unknown fields are ignored.
bool parseDocument(std::string_view text, Document& out, std::string& error);

// The same for a file; messages start with the file's path. A file whose underlay picture
// is missing opens all the same, with the water on the bare sheet: the water is the
// artist's work, and a painting sent alone must show it. Its sheet still names the picture
// (put back, it shows again), and `warning`, when given, says which is missing and where it
// was looked for (missingUnderlay), after the file's path; else it is cleared. The
// commands' --strict refuses such a file instead.
bool loadDocument(const std::string& path, Document& out, std::string& error,
                  std::string* warning = nullptr);

// Empty when `sheet` has no underlay, carries its picture, or its image is there; else a
// message naming the image and where it was looked for (resolveUnderlay of the painting's
// path).
std::string missingUnderlay(const std::string& paintingPath, const SheetSettings& sheet);

// `extraFields`, when given, is written as further top-level members (JSON text such as
// `"recovery": {...}`); readers ignore members they do not know.
std::string serializeDocument(const Document& document, const std::string& extraFields = {});

// Where a painting's underlay image is: an absolute path as it is, a relative one relative
// to the folder of the painting file (so a painting and its image can move together).
std::string resolveUnderlay(const std::string& paintingPath, const std::string& underlay);

// Whether `underlay` (sheet.underlay) names a picture outside the folder of the painting
// at `paintingPath`: an absolute path elsewhere, a relative one that climbs out, or a link
// that leads out (followed without opening anything). A stranger's painting could name any
// file on the disk, to be drawn under the water and end up in a PNG or time-lapse that is
// shared: the app asks before it reads such a picture, and the commands need
// --allow-outside-pictures.
bool underlayOutsideFolder(const std::string& paintingPath, const std::string& underlay);

// What a painting at `paintingPath` names `picture` by in sheet.underlay: relative to the
// painting's folder when the picture lies in it (or a folder in it), so that the two can
// move together; else its absolute path (also for a painting not saved yet, no path).
std::string underlayPathFor(const std::string& paintingPath, const std::string& picture);

// Serializes and writes atomically (see writeFileAtomically): on failure the old file and
// `document` are untouched. Refuses water that is not finite rather than write it.
bool saveDocument(const std::string& path, const Document& document, std::string& error);

// A file of parameters to change: a JSON object with any of the painting file's `params`
// fields, or a painting file, whose parameters are taken whole. Unknown fields are refused.
// On failure returns false with the reason and leaves `out` untouched.
bool loadParamsChange(const std::string& path, ParamsChange& out, std::string& error);

// Appends the shortest text that reads back as exactly `value` (JSON number syntax).
void appendNumber(std::string& out, double value);

}  // namespace wp
