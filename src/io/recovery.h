// Recovery files: what the app autosaves while a painting is open, so that a crash or a
// kill loses nothing. Each running app writes its own file, named after its process ID;
// a file whose process is gone is one to offer back at the next start. A clean exit
// removes its file. A recovery file is an ordinary painting file with one more member,
// "recovery", that says which file the painting came from.
#pragma once

#include "model/document.h"

#include <string>
#include <vector>

namespace wp {

// $WATERPAINT_RECOVERY_DIR, else $XDG_STATE_HOME/waterpaint, else ~/.local/state/waterpaint.
std::string recoveryFolder();

struct RecoveryInfo {
  std::string path;          // the recovery file
  std::string originalPath;  // the painting's own file; empty for a painting never saved
  bool unsavedChanges = true;
  // Set by loadRecovery: what of the painting could not be brought back, for the user (its
  // underlay picture is gone); empty when everything is there.
  std::string warning;
};

class RecoveryFile {
 public:
  // The recovery file of this process, in `folder` (recoveryFolder() by default).
  explicit RecoveryFile(std::string folder = recoveryFolder());
  const std::string& path() const { return path_; }
  // Writes the painting atomically; creates the folder when needed.
  bool write(const Document& document, const std::string& originalPath, bool unsavedChanges,
             std::string& error) const;
  // Removes this process's file (on a clean exit, or after a save made it unneeded).
  void remove() const;

 private:
  std::string folder_;
  std::string path_;
};

// Recovery files in `folder` left by processes that are no longer running, newest first.
std::vector<RecoveryInfo> findOrphanedRecoveries(const std::string& folder = recoveryFolder());

// Loads a recovery file (see loadDocument), reading and parsing it once, and tells where its
// painting came from. A missing underlay picture does not refuse it, unlike loadDocument (the
// file may be the painting's only copy): the document keeps the underlay's path, so the
// picture shows again when it is back and the painting is opened again, and `info.warning`
// names it.
bool loadRecovery(const std::string& path, Document& out, RecoveryInfo& info, std::string& error);

}  // namespace wp
