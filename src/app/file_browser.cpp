#include "app/file_browser.h"

#include "app/contour_import.h"
#include "video/video_writer.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <filesystem>
#include <vector>

namespace wp {
namespace fs = std::filesystem;

namespace {

bool listed(FileBrowser::Purpose purpose, const fs::path& file) {
  if (purpose == FileBrowser::Purpose::Import || purpose == FileBrowser::Purpose::LocatePicture)
    return isPicture(file.string());
  if (purpose == FileBrowser::Purpose::Export) return file.extension() == ".png";
  if (purpose == FileBrowser::Purpose::ExportVideo) return videoFormatOf(file.string()).has_value();
  return file.extension() == ".wpaint" || file.extension() == ".json";  // paintings, old and new
}

// A typed name: a path of its own when absolute, else one in `folder`.
fs::path inFolder(const std::string& folder, const std::string& name) {
  return fs::path(name).is_absolute() ? fs::path(name) : fs::path(folder) / name;
}

}  // namespace

void FileBrowser::show(Purpose purpose, const std::string& folder, const std::string& fileName) {
  purpose_ = purpose;
  std::error_code ec;
  folder_ = folder.empty() ? fs::current_path(ec).string() : folder;
  name_ = fileName;
  error_.clear();
  pendingOpen_ = true;
}

std::optional<std::string> FileBrowser::draw() {
  const bool saving =
      purpose_ == Purpose::Save || purpose_ == Purpose::Export || purpose_ == Purpose::ExportVideo;
  const char* title = purpose_ == Purpose::Save     ? "Save painting as"
                      : purpose_ == Purpose::Export ? "Export the picture as PNG"
                      : purpose_ == Purpose::ExportVideo
                          ? "Export the time-lapse (.mp4, .webp, .gif)"
                      : purpose_ == Purpose::Import        ? "Import a contour picture"
                      : purpose_ == Purpose::LocatePicture ? "Locate the missing picture"
                                                           : "Open painting";
  if (pendingOpen_) {
    ImGui::OpenPopup(title);
    pendingOpen_ = false;
    visible_ = true;
  }
  std::optional<std::string> chosen;
  ImGui::SetNextWindowSize(ImVec2(ImGui::GetFontSize() * 38, ImGui::GetFontSize() * 28),
                           ImGuiCond_Appearing);
  if (!ImGui::BeginPopupModal(title, nullptr)) {
    visible_ = false;
    return chosen;
  }
  ImGui::TextUnformatted(folder_.c_str());
  if (ImGui::Button("Up")) folder_ = fs::path(folder_).parent_path().string();

  std::vector<fs::directory_entry> dirs, files;
  std::error_code ec;
  for (fs::directory_iterator it(folder_, ec), end; !ec && it != end; it.increment(ec)) {
    // Hidden folders and files (a dot first) are not listed, as in every desktop's dialog;
    // typing one's name still opens or saves it.
    if (it->path().filename().string().starts_with('.')) continue;
    std::error_code typeError;
    if (it->is_directory(typeError)) {
      dirs.push_back(*it);
    } else if (listed(purpose_, it->path())) {
      files.push_back(*it);
    }
  }
  auto byName = [](const fs::directory_entry& a, const fs::directory_entry& b) {
    return a.path().filename() < b.path().filename();
  };
  std::sort(dirs.begin(), dirs.end(), byName);
  std::sort(files.begin(), files.end(), byName);

  bool confirm = false;
  ImGui::BeginChild("entries", ImVec2(0, -ImGui::GetFrameHeightWithSpacing() * 3), true);
  if (ec)
    ImGui::TextColored(ImVec4(1, 0.4f, 0.4f, 1), "Cannot list this folder: %s",
                       ec.message().c_str());
  std::string enter;
  for (const auto& d : dirs) {
    const std::string label = "[" + d.path().filename().string() + "]";
    if (ImGui::Selectable(label.c_str(), false, ImGuiSelectableFlags_AllowDoubleClick) &&
        ImGui::IsMouseDoubleClicked(0)) {
      enter = d.path().string();
    }
  }
  for (const auto& f : files) {
    const std::string n = f.path().filename().string();
    if (ImGui::Selectable(n.c_str(), n == name_, ImGuiSelectableFlags_AllowDoubleClick)) {
      name_ = n;
      if (ImGui::IsMouseDoubleClicked(0)) confirm = true;
    }
  }
  ImGui::EndChild();
  if (!enter.empty()) folder_ = enter;

  // The name field has the keyboard from the start, as in every file dialog: a typed name
  // and Enter confirm it (a folder's name enters the folder).
  if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
  if (ImGui::InputText("File name", &name_, ImGuiInputTextFlags_EnterReturnsTrue)) {
    std::error_code dirError;
    const fs::path typed = inFolder(folder_, name_);
    if (!name_.empty() && fs::is_directory(typed, dirError)) {
      folder_ = typed.lexically_normal().string();
      name_.clear();
    } else {
      confirm = true;
    }
    ImGui::SetKeyboardFocusHere(-1);  // keep typing there
  }
  if (!error_.empty()) ImGui::TextColored(ImVec4(1, 0.4f, 0.4f, 1), "%s", error_.c_str());
  if (ImGui::Button(saving                               ? "Save"
                    : purpose_ == Purpose::Import        ? "Import"
                    : purpose_ == Purpose::LocatePicture ? "Use"
                                                         : "Open"))
    confirm = true;
  ImGui::SameLine();
  // ImGui 1.86 takes the backend's key index here (a scancode), not an ImGuiKey.
  const bool cancel =
      ImGui::Button("Cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape));
  if (confirm) {
    if (name_.empty()) {
      error_ = "Choose a file or type its name.";
    } else {
      fs::path p = inFolder(folder_, name_);
      if (saving && p.extension().empty()) {
        p += purpose_ == Purpose::Export        ? ".png"
             : purpose_ == Purpose::ExportVideo ? ".mp4"
                                                : ".wpaint";
      }
      chosen = p.string();
    }
  }
  if (chosen || cancel) {
    visible_ = false;
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
  return chosen;
}

}  // namespace wp
