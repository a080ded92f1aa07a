// The open document: its file, whether it has unsaved changes, its settings and its undo
// history. The one place where paintings are created, opened and saved (autosave and
// recovery belong here too). The live water and parameters are owned by the simulation
// thread; `document.painting` holds them as of the last open or save.
#pragma once

#include "app/sim_thread.h"
#include "app/undo_history.h"
#include "model/document.h"

#include <string>

namespace wp {

class DocumentSession {
 public:
  Document document;
  std::string path;  // empty: not saved yet
  bool dirty = false;
  UndoHistory undo;

  // An empty canvas with the default parameters and settings.
  void reset();
  // Opens `file`. On failure returns false with the reason; the session is untouched. A
  // painting whose underlay picture is missing opens too (loadDocument).
  bool open(const std::string& file, std::string& error);
  // Takes a document already read from `file` (a load done in the background).
  void adopt(Document loaded, const std::string& file);
  // Starts a new painting that will be saved to `file` (a FILE given on the command line
  // that does not exist yet).
  void resetAs(const std::string& file);
  // Writes the document with the simulation's water, parameters, step and history to `file`
  // (atomically). On failure returns false with the reason; the session and any old file
  // are untouched.
  bool save(const std::string& file, const SimThread& sim, std::string& error);

  // The folder of the painting's file; empty while it has none.
  std::string folder() const;

  // The document as it would be saved now.
  Document withLive(const SimThread& sim) const;

  // "name.wpaint* - Waterpaint": the file's name and a mark while there are unsaved changes.
  std::string title() const;
};

}  // namespace wp
