// Writing files so that a failure never leaves a half-written or damaged target, and a
// process killed while writing leaves nothing that the next one does not clear away.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace wp {

// Writes `contents` to a temporary file in the target's folder, flushes it to disk, then
// renames it over `path`. On failure returns false with the reason in `error` (in words a
// user can act on: writeFailure); the old file at `path`, if any, is untouched and no
// temporary file is left behind. Stale temporaries in the folder are cleared first.
bool writeFileAtomically(const std::string& path, std::string_view contents, std::string& error);

// Reads a whole file, refusing files larger than `maxBytes`.
bool readFile(const std::string& path, std::size_t maxBytes, std::string& contents,
              std::string& error);

// Which file a path names and its state, to tell when another program has replaced,
// changed or deleted it (a rename over it gives another inode; an edit in place, another
// time or size).
struct FileStamp {
  bool exists = false;
  std::uint64_t device = 0, inode = 0, size = 0;
  std::int64_t modifiedNs = 0;
  bool operator==(const FileStamp&) const = default;
};
FileStamp stampOf(const std::string& path);

// The pieces every writer of a whole file shares (the painting, the PNG and the video).
// A temporary file beside `path`, opened for writing (0644), to be renamed over it once
// whole: ".NAME.tmp-PID-XXXXXX", hidden, and named after this process, so that one left by
// a process killed while writing can be told from one being written
// (removeStaleTemporaries). Returns the descriptor, or -1 with the reason in `error`.
int createTemporaryBeside(const std::string& path, std::string& temporary, std::string& error);
// Removes the temporaries in `folder` whose process is no longer running: once a folder per
// process (later calls for it return at once).
void removeStaleTemporaries(const std::string& folder);
// Makes a rename into `path`'s folder durable.
void syncFolderOf(const std::string& path);
// "cannot write PATH: " and why, for the errno `code` of a failed create, write, flush or
// rename: a read-only disk, a folder one may not write in, a full disk, a missing folder.
std::string writeFailure(const std::string& path, int code);
// The folder of `path` ("." for a bare name) and its last part.
std::string folderOf(const std::string& path);
std::string fileNameOf(const std::string& path);

}  // namespace wp
