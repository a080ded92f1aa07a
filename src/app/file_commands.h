// The app's file commands, in one unit: New, Open (browsed, recent, dropped), Save, Save As,
// Quit and the re-flow, each asked about unsaved changes first when it would drop them; the
// file browser and what its choice does (a painting to open or save as, a picture to import,
// a PNG or time-lapse to export); a big open or save runs as the app's background job
// (background_job.h). The command that waits on the unsaved-changes question, or
// on the save that its answer asked for, is stored here once.
#pragma once

#include "app/autosave.h"
#include "app/background_job.h"
#include "app/document_session.h"
#include "app/file_browser.h"
#include "app/sim_thread.h"

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

namespace wp {

enum class UnsavedAnswer { Save, Discard, Cancel };

class FileCommands {
 public:
  // What the commands ask of the app around them.
  struct Hooks {
    // Why a file did not open or save, or what did not open with it (a missing picture).
    std::function<void(const std::string&)> message;
    // Why a save failed; the app offers Save As with it.
    std::function<void(const std::string&)> saveFailed;
    std::function<void()> loaded;   // the session holds another painting: simulate that one
    std::function<void()> fitView;  // a new painting: the whole canvas in the window
    std::function<void()> quit;
    std::function<void()> reflow;  // the re-flow, once no unsaved changes stand in its way
    std::function<void(const std::string&)> importPicture;
    std::function<void(const std::string&, double scale)> exportPng;
    std::function<void(const std::string&)> exportVideo;
    // A painting was opened from its file (after `loaded`): the app looks at its picture.
    std::function<void()> opened;
    // The picture the user found for a painting's missing one (browseToLocatePicture).
    std::function<void(const std::string&)> locatedPicture;
  };
  // The commands that replace the painting on screen, and so ask first.
  enum class Command { None, New, Open, Browse, Quit, Reflow };

  // Files of at least `backgroundFileBytes` open, and paintings whose file would be that
  // large save, as `jobs` (the app's one background job runner).
  FileCommands(DocumentSession& session, SimThread& sim, Autosaver& autosave, BackgroundJob& jobs,
               std::uint64_t backgroundFileBytes, Hooks hooks);

  // Runs `command` (`file`: the painting for Open), or, while there are unsaved changes,
  // asks first (askingUnsaved) and runs it once answered.
  void request(Command command, const std::string& file = {});
  // Runs `command` now, without asking.
  void perform(Command command, const std::string& file = {});
  bool askingUnsaved() const { return pending_ && !pending_->saving; }
  void answerUnsaved(UnsavedAnswer answer);

  // Saves to the painting's file; a painting never saved asks where (browseToSaveAs). True
  // when saved now (false also while a big save runs on in the background).
  bool save();
  bool saveAs(const std::string& file);
  // The browser for a picture to take the place of the painting's missing underlay.
  void browseToLocatePicture();
  // File > Save As and Ctrl+Shift+S: the browser at the painting's folder, with its name.
  void browseToSaveAs();
  void browseToOpen() { request(Command::Browse); }
  void browseToImport();
  void browseToExportPng(double scale);  // the whole canvas at `scale` pixels a unit
  void browseToExportVideo();
  bool browsing() const { return browser_.visible(); }
  const FileBrowser& browser() const { return browser_; }
  // What the browser's confirm does with the file chosen for `purpose`.
  void fileChosen(FileBrowser::Purpose purpose, const std::string& file);

  // Each frame, in the app's order of modals (after the job's progress bar): the
  // unsaved-changes question, the file browser.
  void drawUnsavedQuestion();
  void drawBrowser();

 private:
  // The command waiting on the question (saving false), or on the save its answer asked
  // for (saving true: a file to choose first, or a big save running on). Dropped when that
  // save is cancelled or fails.
  struct Pending {
    Command command = Command::None;
    std::string file;
    bool saving = false;
  };
  void open(const std::string& file);
  void saveFailed(const std::string& error);
  void performAfterSave();  // the command the question was for, once saved

  DocumentSession& session_;
  SimThread& sim_;
  Autosaver& autosave_;
  BackgroundJob& jobs_;
  std::uint64_t backgroundFileBytes_;
  Hooks hooks_;
  FileBrowser browser_;
  double exportScale_ = 1.0;
  std::optional<Pending> pending_;
  // The browser for Open was shown once the unsaved changes were answered for: the file
  // chosen in it opens without asking again.
  bool openAnswered_ = false;
};

}  // namespace wp
