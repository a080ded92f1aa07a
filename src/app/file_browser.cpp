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

bool saves(FileBrowser::Purpose p) {
  using P = FileBrowser::Purpose;
  return p == P::Save || p == P::Export || p == P::ExportVideo;
}

const char* titleOf(FileBrowser::Purpose p) {
  switch (p) {
    case FileBrowser::Purpose::Open: return "Open painting";
    case FileBrowser::Purpose::Save: return "Save painting as";
    case FileBrowser::Purpose::Import: return "Import a contour picture";
    case FileBrowser::Purpose::Export: return "Export the picture as PNG";
    case FileBrowser::Purpose::ExportVideo: return "Export the time-lapse (.mp4, .webp, .gif)";
    case FileBrowser::Purpose::LocatePicture: return "Locate the missing picture";
  }
  return "";
}

const char* confirmLabelOf(FileBrowser::Purpose p) {
  if (saves(p)) return "Save";
  if (p == FileBrowser::Purpose::Import) return "Import";
  if (p == FileBrowser::Purpose::LocatePicture) return "Use";
  return "Open";
}

// What a name typed without an extension gets when saving.
const char* defaultExtensionOf(FileBrowser::Purpose p) {
  if (p == FileBrowser::Purpose::Export) return ".png";
  if (p == FileBrowser::Purpose::ExportVideo) return ".mp4";
  return ".wpaint";
}

const ImVec4 kErrorColour(1, 0.4f, 0.4f, 1);

}  // namespace

void FileBrowser::show(Purpose purpose, const std::string& folder, const std::string& fileName) {
  purpose_ = purpose;
  std::error_code ec;
  folder_ = folder.empty() ? fs::current_path(ec).string() : folder;
  name_ = fileName;
  error_.clear();
  listing_ = {};  // listed afresh, for this purpose
  pendingOpen_ = true;
}

void FileBrowser::list() {
  const auto now = std::chrono::steady_clock::now();
  if (listing_.folder == folder_ && now - listing_.at < std::chrono::seconds(1)) return;
  listing_ = Listing{folder_, {}, {}, {}, now};
  std::error_code ec;
  for (fs::directory_iterator it(folder_, ec), end; !ec && it != end; it.increment(ec)) {
    // Hidden folders and files (a dot first) are not listed, as in every desktop's dialog;
    // typing one's name still opens or saves it.
    const std::string name = it->path().filename().string();
    if (name.starts_with('.')) continue;
    std::error_code typeError;
    if (it->is_directory(typeError)) {
      listing_.folders.push_back(name);
    } else if (listed(purpose_, it->path())) {
      listing_.files.push_back(name);
    }
  }
  if (ec) listing_.error = ec.message();
  std::sort(listing_.folders.begin(), listing_.folders.end());
  std::sort(listing_.files.begin(), listing_.files.end());
}

bool FileBrowser::drawEntries() {
  list();
  bool confirm = false;
  std::string enter;
  ImGui::BeginChild("entries", ImVec2(0, -ImGui::GetFrameHeightWithSpacing() * 3), true);
  if (!listing_.error.empty())
    ImGui::TextColored(kErrorColour, "Cannot list this folder: %s", listing_.error.c_str());
  for (const std::string& d : listing_.folders) {
    const std::string label = "[" + d + "]";
    if (ImGui::Selectable(label.c_str(), false, ImGuiSelectableFlags_AllowDoubleClick) &&
        ImGui::IsMouseDoubleClicked(0)) {
      enter = (fs::path(folder_) / d).string();
    }
  }
  for (const std::string& f : listing_.files) {
    if (ImGui::Selectable(f.c_str(), f == name_, ImGuiSelectableFlags_AllowDoubleClick)) {
      name_ = f;
      if (ImGui::IsMouseDoubleClicked(0)) confirm = true;
    }
  }
  ImGui::EndChild();
  if (!enter.empty()) folder_ = enter;
  return confirm;
}

bool FileBrowser::drawNameField() {
  // The name field has the keyboard from the start, as in every file dialog: a typed name
  // and Enter confirm it (a folder's name enters the folder).
  if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
  if (!ImGui::InputText("File name", &name_, ImGuiInputTextFlags_EnterReturnsTrue)) return false;
  ImGui::SetKeyboardFocusHere(-1);  // keep typing there
  std::error_code dirError;
  const fs::path typed = inFolder(folder_, name_);
  if (!name_.empty() && fs::is_directory(typed, dirError)) {
    folder_ = typed.lexically_normal().string();
    name_.clear();
    return false;
  }
  return true;
}

std::optional<std::string> FileBrowser::chosenPath() {
  if (name_.empty()) {
    error_ = "Choose a file or type its name.";
    return std::nullopt;
  }
  fs::path p = inFolder(folder_, name_);
  if (saves(purpose_) && p.extension().empty()) p += defaultExtensionOf(purpose_);
  return p.string();
}

std::optional<std::string> FileBrowser::draw() {
  const char* title = titleOf(purpose_);
  if (pendingOpen_) {
    ImGui::OpenPopup(title);
    pendingOpen_ = false;
    visible_ = true;
  }
  ImGui::SetNextWindowSize(ImVec2(ImGui::GetFontSize() * 38, ImGui::GetFontSize() * 28),
                           ImGuiCond_Appearing);
  if (!ImGui::BeginPopupModal(title, nullptr)) {
    visible_ = false;
    return std::nullopt;
  }
  ImGui::TextUnformatted(folder_.c_str());
  if (ImGui::Button("Up")) folder_ = fs::path(folder_).parent_path().string();
  bool confirm = drawEntries();
  confirm = drawNameField() || confirm;
  if (!error_.empty()) ImGui::TextColored(kErrorColour, "%s", error_.c_str());
  confirm = ImGui::Button(confirmLabelOf(purpose_)) || confirm;
  ImGui::SameLine();
  // ImGui 1.86 takes the backend's key index here (a scancode), not an ImGuiKey.
  const bool cancel =
      ImGui::Button("Cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape));
  const std::optional<std::string> chosen = confirm ? chosenPath() : std::nullopt;
  if (chosen || cancel) {
    visible_ = false;
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
  return chosen;
}

}  // namespace wp
