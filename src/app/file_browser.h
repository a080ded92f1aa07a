// A file browser drawn in ImGui (no native dialog library): folders and painting files of
// one folder, a file name field, and OK/Cancel. Used for Open and Save As.
#pragma once

#include <optional>
#include <string>

namespace wp {

class FileBrowser {
 public:
  // Opens the browser at `folder` (the current painting's folder, or the working folder).
  void show(bool forSaving, const std::string& folder, const std::string& fileName = {});
  bool visible() const { return visible_ || pendingOpen_; }
  bool forSaving() const { return saving_; }
  // Draws it when visible; returns the chosen path once, when the user confirms.
  std::optional<std::string> draw();

 private:
  bool visible_ = false, pendingOpen_ = false, saving_ = false;
  std::string folder_, name_, error_;
};

}  // namespace wp
