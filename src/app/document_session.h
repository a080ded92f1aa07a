// The open document: its file, whether it has unsaved changes, its settings and its undo
// history. The one place where paintings are created, opened and saved (autosave and
// recovery belong here too). The live water and parameters are owned by the simulation
// thread; `document.painting` holds them as of the last open or save.
#pragma once

#include "app/sim_thread.h"
#include "app/undo_history.h"
#include "io/atomic_file.h"
#include "model/document.h"

#include <string>

namespace wp {

class DocumentSession {
 public:
  Document document;
  std::string path;  // empty: not saved yet
  bool dirty = false;
  UndoHistory undo;
  // The painting's file as of the last open or save (fileChangedOnDisk).
  FileStamp stamp;

  // An empty canvas with the default parameters and settings.
  void reset();
  // Opens `file`. On failure returns false with the reason; the session is untouched. A
  // painting whose underlay picture is missing opens too (loadDocument).
  bool open(const std::string& file, std::string& error);
  // Takes `loaded` as the open painting, belonging in `file`: as read from it (a load done in
  // the background), or, `inFile` false, not in it yet (a restored recovery, a re-flow:
  // unsaved changes, `file` empty for an untitled one).
  void adopt(Document loaded, const std::string& file, bool inFile = true);
  // Starts a new painting that will be saved to `file` (a FILE given on the command line
  // that does not exist yet).
  void resetAs(const std::string& file);
  // Writes the document with the simulation's water, parameters, step and history to `file`
  // (atomically). On failure returns false with the reason; the session and any old file
  // are untouched.
  bool save(const std::string& file, const SimThread& sim, std::string& error);
  // The two halves of save, for a save written in the background: the document as it goes
  // to `file` (its underlay named from that folder), and, once written, taking it as saved.
  Document toSave(const std::string& file, const SimThread& sim) const;
  void markSaved(Document saved, const std::string& file);
  // Whether the painting's file is no longer the one last opened or saved: another program
  // replaced, changed or deleted it. The new state is taken as known, so a change is told once.
  bool fileChangedOnDisk();

  // The folder of the painting's file; empty while it has none.
  std::string folder() const;

  // The document as it would be saved now.
  Document withLive(const SimThread& sim) const;

  // "name.wpaint* - Waterpaint": the file's name and a mark while there are unsaved changes.
  std::string title() const;
};

}  // namespace wp
