#include "app/file_commands.h"

#include "app/question.h"

#include "io/painting_file.h"

#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <memory>
#include <utility>

namespace wp {
namespace fs = std::filesystem;

FileCommands::FileCommands(DocumentSession& session, SimThread& sim, Autosaver& autosave,
                           BackgroundJob& jobs, std::uint64_t backgroundFileBytes, Hooks hooks)
    : session_(session),
      sim_(sim),
      autosave_(autosave),
      jobs_(jobs),
      backgroundFileBytes_(backgroundFileBytes),
      hooks_(std::move(hooks)) {}

void FileCommands::request(Command command, const std::string& file) {
  const bool answered = command == Command::Open && std::exchange(openAnswered_, false);
  if (session_.dirty && command != Command::None && !answered) {
    pending_ = Pending{command, file, false};
    return;
  }
  perform(command, file);
}

void FileCommands::perform(Command command, const std::string& file) {
  switch (command) {
    case Command::None: break;
    case Command::New:
      autosave_.discard();
      session_.reset();
      hooks_.fitView();
      hooks_.loaded();
      break;
    case Command::Open: open(file); break;
    case Command::Browse:
      browser_.show(FileBrowser::Purpose::Open, session_.folder());
      openAnswered_ = true;  // asked already, or nothing to ask
      break;
    case Command::Quit:
      autosave_.discard();  // a clean exit leaves nothing to recover
      hooks_.quit();
      break;
    case Command::Reflow: hooks_.reflow(); break;
  }
}

void FileCommands::open(const std::string& file) {
  std::error_code ec;
  const std::uintmax_t bytes = fs::file_size(file, ec);
  if (!ec && bytes >= backgroundFileBytes_) {
    // A big painting: read on a worker, the window stays alive behind a progress bar.
    jobs_.start("Opening " + fs::path(file).filename().string(), static_cast<double>(bytes) / 15e6,
                [this, file]() -> std::function<void()> {
                  auto loaded = std::make_shared<Document>();
                  std::string error;
                  const bool ok = loadDocument(file, *loaded, error);
                  return [this, loaded, ok, error, file] {
                    if (!ok) return hooks_.message(error);  // the painting on screen stays
                    session_.adopt(std::move(*loaded), file);
                    autosave_.discard();
                    hooks_.loaded();
                    hooks_.opened();
                  };
                });
    return;
  }
  std::string error;
  // On failure the session, and so the painting on screen, stay as they were.
  if (session_.open(file, error)) {
    autosave_.discard();
    hooks_.loaded();
    hooks_.opened();
  } else {
    hooks_.message(error);
  }
}

void FileCommands::answerUnsaved(UnsavedAnswer answer) {
  Pending asked;
  if (askingUnsaved()) {
    asked = std::move(*pending_);
    pending_.reset();
  }
  if (answer == UnsavedAnswer::Cancel) return;
  if (answer == UnsavedAnswer::Save && !save()) {
    // Not saved yet: a painting never saved asks for its file first, and a big save runs
    // on behind a progress bar. Either way the command goes on once the painting is saved,
    // and is dropped, with the painting kept, if the save is cancelled or fails.
    if (jobs_.busy() || browser_.visible()) {
      asked.saving = true;
      pending_ = std::move(asked);
    }
    return;
  }
  perform(asked.command, asked.file);
}

void FileCommands::performAfterSave() {
  if (!pending_ || !pending_->saving) return;
  const Pending then = std::move(*pending_);
  pending_.reset();
  perform(then.command, then.file);
}

bool FileCommands::save() {
  if (session_.path.empty()) {
    browseToSaveAs();
    return false;
  }
  return saveAs(session_.path);
}

void FileCommands::browseToSaveAs() {
  browser_.show(
      FileBrowser::Purpose::Save, session_.folder(),
      session_.path.empty() ? "painting.wpaint" : fs::path(session_.path).filename().string());
}

void FileCommands::browseToImport() {
  browser_.show(FileBrowser::Purpose::Import, session_.folder());
}

void FileCommands::browseToLocatePicture() {
  browser_.show(FileBrowser::Purpose::LocatePicture, session_.folder());
}

void FileCommands::browseToExportPng(double scale) {
  exportScale_ = scale;
  browser_.show(FileBrowser::Purpose::Export, {}, "painting.png");
}

void FileCommands::browseToExportVideo() {
  browser_.show(FileBrowser::Purpose::ExportVideo, {}, "painting.mp4");
}

bool FileCommands::saveAs(const std::string& file) {
  std::string error;
  if (!sim_.playing()) sim_.waitIdle();  // the stroke just painted is in the file
  const std::shared_ptr<const SimState> live = sim_.current();
  if (live->water.size() * kFileBytesPerParticle >= backgroundFileBytes_) {
    auto doc = std::make_shared<Document>(session_.toSave(file, sim_));
    jobs_.start("Saving " + fs::path(file).filename().string(),
                static_cast<double>(live->water.size()) / 1e6,
                [this, doc, file]() -> std::function<void()> {
                  std::string failure;
                  const bool ok = saveDocument(file, *doc, failure);
                  return [this, doc, ok, failure, file] {
                    if (!ok) return saveFailed(failure);
                    session_.markSaved(std::move(*doc), file);  // the progress bar kept it still
                    autosave_.discard();
                    performAfterSave();
                  };
                });
    return false;  // not saved yet
  }
  // A failed save says why; the painting and any old file stay as they were.
  if (!session_.save(file, sim_, error)) {
    saveFailed(error);
    return false;
  }
  autosave_.discard();  // the file holds it now
  return true;
}

void FileCommands::saveFailed(const std::string& error) {
  if (pending_ && pending_->saving) pending_.reset();  // what the save was for is dropped
  hooks_.saveFailed("The painting was not saved: " + error +
                    ". It is still open here, as it was: save it somewhere else with Save As.");
}

void FileCommands::fileChosen(FileBrowser::Purpose purpose, const std::string& file) {
  switch (purpose) {
    case FileBrowser::Purpose::Save:
      if (saveAs(file)) performAfterSave();  // none asked: performs nothing
      break;
    case FileBrowser::Purpose::Import: hooks_.importPicture(file); break;
    case FileBrowser::Purpose::Export: hooks_.exportPng(file, exportScale_); break;
    case FileBrowser::Purpose::ExportVideo: hooks_.exportVideo(file); break;
    case FileBrowser::Purpose::Open: request(Command::Open, file); break;
    case FileBrowser::Purpose::LocatePicture: hooks_.locatedPicture(file); break;
  }
}

void FileCommands::drawUnsavedQuestion() {
  drawQuestion(
      "Unsaved changes", true, [this] { return askingUnsaved(); },
      [this] {
        ImGui::Text("%s has unsaved changes.",
                    session_.path.empty() ? "This painting" : session_.path.c_str());
        if (ImGui::Button("Save")) answerUnsaved(UnsavedAnswer::Save);
        ImGui::SameLine();
        if (ImGui::Button("Don't save")) answerUnsaved(UnsavedAnswer::Discard);
        ImGui::SameLine();
        if (leaveAsItIsButton("Cancel"))  // the painting stays as it is
          answerUnsaved(UnsavedAnswer::Cancel);
      });
}

void FileCommands::drawBrowser() {
  const FileBrowser::Purpose purpose = browser_.purpose();
  if (const auto chosen = browser_.draw()) fileChosen(purpose, *chosen);
  if (!browser_.visible()) openAnswered_ = false;  // cancelled: the next Open asks
  // The save that the unsaved-changes question asked for was cancelled (or failed, and
  // said why): what it was for is dropped.
  if (pending_ && pending_->saving && !jobs_.busy() && !browser_.visible()) pending_.reset();
}

}  // namespace wp
