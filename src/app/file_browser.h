// A file browser drawn in ImGui (no native dialog library): folders and painting files of
// one folder, a file name field, and OK/Cancel. Used for Open and Save As.
#pragma once

#include <optional>
#include <string>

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
  bool visible_ = false, pendingOpen_ = false;
  Purpose purpose_ = Purpose::Open;
  std::string folder_, name_, error_;
};

}  // namespace wp
