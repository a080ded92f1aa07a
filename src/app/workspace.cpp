#include "app/workspace.h"

#include "app/panel_rects.h"
#include "app/theme.h"
#include "io/atomic_file.h"

#include <imgui.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

namespace wp {
namespace fs = std::filesystem;

namespace {

constexpr const char* kNames[kPanelCount] = {"Method", "Inks",   "Simulation",
                                             "View",   "Render", "Stats"};
constexpr float kMinWidth = 240, kMaxWidth = 640;  // a column's, in design points
constexpr int kSettingsVersion = 1;

const char* edgeName(Edge e) {
  return e == Edge::Left ? "left" : "right";
}

}  // namespace

const char* panelName(PanelId id) {
  return kNames[static_cast<int>(id)];
}

// ---- the settings file ----------------------------------------------------------------

std::string defaultSettingsPath() {
  if (const char* file = std::getenv("WATERPAINT_SETTINGS"); file && *file) return file;
  fs::path folder;
  if (const char* config = std::getenv("XDG_CONFIG_HOME"); config && *config) {
    folder = config;
  } else {
    const char* home = std::getenv("HOME");
    folder = fs::path(home && *home ? home : "/tmp") / ".config";
  }
  return (folder / "waterpaint" / "settings.json").string();
}

bool loadLayout(const std::string& path, Layout& layout, std::string& error) {
  layout = Layout{};
  std::error_code ec;
  if (!fs::exists(path, ec)) return true;
  std::string text;
  if (!readFile(path, 1 << 20, text, error)) return false;
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  // Anything that makes no sense leaves the whole layout at its defaults: half of an old
  // layout would be more confusing than none.
  auto bad = [&](const std::string& why) {
    layout = Layout{};
    error = path + ": " + why + "; the panels start where they do by default";
    return false;
  };
  if (!j.is_object()) return bad("not a JSON object");
  if (!j.contains("version") || !j["version"].is_number_integer() ||
      j["version"].get<int>() != kSettingsVersion)
    return bad("not a version " + std::to_string(kSettingsVersion) + " settings file");
  if (!j.contains("panels") || !j["panels"].is_object()) return bad("no \"panels\" object");
  for (int i = 0; i < kPanelCount; ++i) {
    if (!j["panels"].contains(kNames[i])) continue;  // a panel added since: its default
    const nlohmann::json& p = j["panels"][kNames[i]];
    if (!p.is_object() || !p.contains("edge") || !p["edge"].is_string() || !p.contains("open") ||
        !p["open"].is_boolean() || !p.contains("shown") || !p["shown"].is_boolean())
      return bad(std::string("panel ") + kNames[i] + " needs \"edge\", \"open\" and \"shown\"");
    const std::string edge = p["edge"].get<std::string>();
    if (edge != "left" && edge != "right")
      return bad(std::string("panel ") + kNames[i] + "'s edge is \"" + edge +
                 "\", not \"left\" or \"right\"");
    layout.panels[i] = PanelPlace{edge == "left" ? Edge::Left : Edge::Right, p["open"].get<bool>(),
                                  p["shown"].get<bool>()};
  }
  for (auto [key, width] :
       {std::pair{"left_width", &layout.leftWidth}, std::pair{"right_width", &layout.rightWidth}}) {
    if (!j.contains(key)) continue;
    if (!j[key].is_number() || !(j[key].get<double>() >= kMinWidth) ||
        !(j[key].get<double>() <= kMaxWidth))
      return bad(std::string("\"") + key + "\" is not a width from " +
                 std::to_string(static_cast<int>(kMinWidth)) + " to " +
                 std::to_string(static_cast<int>(kMaxWidth)));
    *width = j[key].get<float>();
  }
  return true;
}

bool saveLayout(const std::string& path, const Layout& layout, std::string& error) {
  nlohmann::json j;
  j["version"] = kSettingsVersion;
  for (int i = 0; i < kPanelCount; ++i) {
    const PanelPlace& p = layout.panels[i];
    j["panels"][kNames[i]] = {{"edge", edgeName(p.edge)}, {"open", p.open}, {"shown", p.shown}};
  }
  if (layout.leftWidth > 0) j["left_width"] = layout.leftWidth;
  if (layout.rightWidth > 0) j["right_width"] = layout.rightWidth;
  std::error_code ec;
  const fs::path folder = fs::path(path).parent_path();
  if (!folder.empty()) fs::create_directories(folder, ec);
  if (ec) {
    error = "cannot create " + folder.string() + ": " + ec.message();
    return false;
  }
  return writeFileAtomically(path, j.dump(2) + "\n", error);
}

// ---- the geometry ---------------------------------------------------------------------

double Workspace::menuBarHeight() const {
  // ImGui's main menu bar: one line of text and the frame's padding above and below.
  return theme::kFontSize * scale_ + 2 * ImGui::GetStyle().FramePadding.y;
}

double Workspace::toolBarHeight() const {
  return (theme::kToolButton + 2 * theme::kToolBarPadding) * scale_;
}

bool Workspace::columnShown(Edge edge) const {
  return std::any_of(layout_.panels.begin(), layout_.panels.end(),
                     [&](const PanelPlace& p) { return p.shown && p.edge == edge; });
}

double Workspace::columnWidth(Edge edge) const {
  const float w = edge == Edge::Left ? layout_.leftWidth : layout_.rightWidth;
  return (w > 0 ? w : theme::kPanelWidth) * scale_;
}

ScreenRect Workspace::freeArea(const ScreenSize& screen, bool panelsShown) const {
  ScreenRect r{0, 0, screen.width, screen.height};
  if (!panelsShown) return r;
  r.y0 = std::min(screen.height, menuBarHeight() + toolBarHeight());
  if (columnShown(Edge::Left)) r.x0 = columnWidth(Edge::Left);
  if (columnShown(Edge::Right)) r.x1 = screen.width - columnWidth(Edge::Right);
  // A window narrower than its columns: the canvas gets what is left, at least nothing.
  if (r.x1 < r.x0) r.x1 = r.x0;
  return r;
}

// ---- drawing --------------------------------------------------------------------------

void Workspace::drawColumns(const ScreenSize& screen, PanelRects& rects,
                            const std::function<void(PanelId)>& contents) {
  for (ScreenRect& h : headers_) h = ScreenRect{};
  // After a new layout, the columns take their widths from it.
  const bool force = forceWidths_;
  forceWidths_ = false;
  drawColumn(Edge::Left, screen, rects, contents, force);
  drawColumn(Edge::Right, screen, rects, contents, force);
}

void Workspace::drawColumn(Edge edge, const ScreenSize& screen, PanelRects& rects,
                           const std::function<void(PanelId)>& contents, bool force) {
  if (!columnShown(edge)) return;
  const float top = static_cast<float>(menuBarHeight() + toolBarHeight());
  const float height = std::max(1.f, static_cast<float>(screen.height) - top);
  const float width = static_cast<float>(columnWidth(edge));
  const float x = edge == Edge::Left ? 0 : static_cast<float>(screen.width) - width;
  ImGui::SetNextWindowPos(ImVec2(x, top), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(width, height), force ? ImGuiCond_Always : ImGuiCond_Appearing);
  // Resizable on its inner side only in effect: the outer side is pinned to the edge, and
  // the height is the window's.
  ImGui::SetNextWindowSizeConstraints(ImVec2(kMinWidth * scale_, height),
                                      ImVec2(kMaxWidth * scale_, height));
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoMove |
                                 ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings |
                                 ImGuiWindowFlags_NoBringToFrontOnFocus |
                                 ImGuiWindowFlags_NoFocusOnAppearing;
  ImGui::PushStyleVar(ImGuiStyleVar_WindowRounding, 0);
  const bool visible =
      ImGui::Begin(edge == Edge::Left ? "Panels (left)" : "Panels (right)", nullptr, flags);
  ImGui::PopStyleVar();
  if (visible) {
    for (int i = 0; i < kPanelCount; ++i) {
      PanelPlace& place = layout_.panels[i];
      if (!place.shown || place.edge != edge) continue;
      // The layout holds the fold, ImGui's own state follows it (a click still toggles it
      // in the call): a panel moved to the other column, a new header there, stays as it was.
      ImGui::SetNextItemOpen(place.open, ImGuiCond_Always);
      place.open = ImGui::CollapsingHeader(kNames[i]);
      const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
      headers_[i] = ScreenRect{a.x, a.y, b.x, b.y};
      if (ImGui::BeginPopupContextItem()) {
        const Edge other = edge == Edge::Left ? Edge::Right : Edge::Left;
        if (ImGui::MenuItem(other == Edge::Left ? "Move to the left edge"
                                                : "Move to the right edge"))
          place.edge = other;
        if (ImGui::MenuItem("Hide this panel")) place.shown = false;
        if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) ImGui::CloseCurrentPopup();
        ImGui::EndPopup();
      }
      if (place.open) {
        ImGui::PushID(i);
        ImGui::Indent(ImGui::GetStyle().IndentSpacing * 0.5f);
        ImGui::PushItemWidth(-ImGui::GetFontSize() * theme::kLabelWidth);  // labels in full
        contents(static_cast<PanelId>(i));
        ImGui::PopItemWidth();
        ImGui::Unindent(ImGui::GetStyle().IndentSpacing * 0.5f);
        ImGui::Spacing();
        ImGui::PopID();
      }
    }
    // The user's resize of the inner side (ImGui moved and sized the window): kept.
    const float w = ImGui::GetWindowWidth() / scale_;
    if (std::abs(w - width / scale_) > 0.5f)
      (edge == Edge::Left ? layout_.leftWidth : layout_.rightWidth) = std::round(w);
  }
  rects.note();
  ImGui::End();
}

void Workspace::drawMenuItems() {
  for (int i = 0; i < kPanelCount; ++i)
    ImGui::MenuItem(kNames[i], nullptr, &layout_.panels[i].shown);
  ImGui::Separator();
  for (Edge edge : {Edge::Left, Edge::Right}) {
    if (ImGui::MenuItem(edge == Edge::Left ? "All panels on the left"
                                           : "All panels on the right")) {
      for (PanelPlace& p : layout_.panels) p.edge = edge;
    }
  }
  if (ImGui::MenuItem("Reset the layout")) setLayout(Layout{});
}

SettingsFile::SettingsFile(const std::string& path)
    : path_(path.empty() ? defaultSettingsPath() : path) {}

Layout SettingsFile::load() {
  Layout layout;
  if (std::string error; !loadLayout(path_, layout, error))
    std::fprintf(stderr, "waterpaint: %s\n", error.c_str());
  saved_ = layout;
  return layout;
}

void SettingsFile::keep(const Layout& layout) {
  if (layout == saved_) return;
  saved_ = layout;
  std::string error;
  if (!saveLayout(path_, saved_, error))
    std::fprintf(stderr, "waterpaint: the panels' layout was not kept: %s\n", error.c_str());
}

}  // namespace wp
