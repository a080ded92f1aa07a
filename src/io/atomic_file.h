// Writing files so that a failure never leaves a half-written or damaged target.
#pragma once

#include <string>
#include <string_view>

namespace wp {

// Writes `contents` to a temporary file in the target's folder, flushes it to disk, then
// renames it over `path`. On failure returns false with the reason in `error`; the old
// file at `path`, if any, is untouched and no temporary file is left behind.
bool writeFileAtomically(const std::string& path, std::string_view contents, std::string& error);

// Reads a whole file, refusing files larger than `maxBytes`.
bool readFile(const std::string& path, std::size_t maxBytes, std::string& contents,
              std::string& error);

}  // namespace wp
