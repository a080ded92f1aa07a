// A file browser drawn in ImGui (no native dialog library): folders and painting files of
// one folder, a file name field, and OK/Cancel. Used for Open and Save As.
#pragma once

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace wp {

class FileBrowser {
 public:
  enum class Purpose { Open, Save, Import, Export, ExportVideo, LocatePicture };
  // Opens the browser at `folder` (the current painting's folder, or the working folder).
  // Open and Save list painting files (.wpaint, and .json as paintings were saved before;
  // Save adds .wpaint to a name without an extension); Import and LocatePicture (a painting's
  // missing underlay) list pictures; Export lists PNG files; ExportVideo lists MP4, WebP and GIF
  // files.
  void show(Purpose purpose, const std::string& folder, const std::string& fileName = {});
  bool visible() const { return visible_ || pendingOpen_; }
  Purpose purpose() const { return purpose_; }
  // Where it opened, and the file name it offers (tests).
  const std::string& folder() const { return folder_; }
  const std::string& fileName() const { return name_; }
  // Draws it when visible; returns the chosen path once, when the user confirms.
  std::optional<std::string> draw();

 private:
  // The folder's entries as last listed: listed again when the folder changes, and once a
  // second while the browser shows (a file another program writes appears), not every frame.
  struct Listing {
    std::string folder;
    std::vector<std::string> folders, files;  // names, sorted
    std::string error;                        // why the folder cannot be listed
    std::chrono::steady_clock::time_point at;
  };
  void list();
  bool drawEntries();    // true: a file double-clicked; a folder double-clicked is entered
  bool drawNameField();  // true: a name typed and Enter (a folder's name enters it)
  std::optional<std::string> chosenPath();  // the file confirmed, or a message in error_

  bool visible_ = false, pendingOpen_ = false;
  Purpose purpose_ = Purpose::Open;
  std::string folder_, name_, error_;
  Listing listing_;
};

}  // namespace wp
