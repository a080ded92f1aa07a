// The workspace: the menu bar and the tool bar along the top, the panels docked in a column
// on the window's left or right edge, each one a section that folds, and the canvas in the
// area they leave free. Where each panel is, whether it is shown and folded, and how wide
// the columns are: the Layout, kept between runs in the app's settings file.
//
// Dear ImGui 1.86 (Debian's) has no docking, so the docks are ours: a column is one ImGui
// window pinned to its edge, full height, resizable on its inner side; its panels are
// collapsing headers in it, in a fixed order. Right-click a panel's title to move it to the
// other edge; the Panels menu shows and hides each one and resets the layout.
#pragma once

#include "app/view.h"

#include <array>
#include <functional>
#include <string>

namespace wp {

class PanelRects;

enum class PanelId { Method, Inks, Simulation, View, Render, Stats };
inline constexpr int kPanelCount = 6;
const char* panelName(PanelId id);  // its title, and its key in the settings file

enum class Edge { Left, Right };

struct PanelPlace {
  Edge edge = Edge::Right;
  bool open = false;  // unfolded
  bool shown = true;  // in its column at all (the Panels menu)
  bool operator==(const PanelPlace&) const = default;
};

struct Layout {
  // By PanelId. The defaults: every panel on the right, the Method panel (the heart of the
  // method, tuned live) open and the rest folded, out of the painting's way.
  std::array<PanelPlace, kPanelCount> panels = {PanelPlace{Edge::Right, true, true},
                                                PanelPlace{},
                                                PanelPlace{},
                                                PanelPlace{},
                                                PanelPlace{},
                                                PanelPlace{}};
  float leftWidth = 0, rightWidth = 0;  // design points; 0: the theme's width
  PanelPlace& operator[](PanelId id) { return panels[static_cast<int>(id)]; }
  const PanelPlace& operator[](PanelId id) const { return panels[static_cast<int>(id)]; }
  bool operator==(const Layout&) const = default;
};

// The settings file: $XDG_CONFIG_HOME/waterpaint/settings.json, else
// ~/.config/waterpaint/settings.json (WATERPAINT_SETTINGS names another).
std::string defaultSettingsPath();
// Reads the layout from the settings file. No file: the default layout, no error. A file
// that cannot be read or makes no sense: the default layout, false and why (the file is
// left alone until the layout changes).
bool loadLayout(const std::string& path, Layout& layout, std::string& error);
// Writes it (atomically: an old file stays whole if this fails); creates the folder.
bool saveLayout(const std::string& path, const Layout& layout, std::string& error);

// The settings file as the app keeps it: read as it starts, written again whenever the
// layout is no longer what the file holds, so that the panels are where the user left them
// in the next run, and the file is not written every frame.
class SettingsFile {
 public:
  // `path`: the file; empty: defaultSettingsPath().
  explicit SettingsFile(const std::string& path = {});
  // The layout it holds. A settings file that makes no sense costs nothing: the default
  // layout, and why on stderr.
  Layout load();
  // `layout` written when the file holds another; a failure is said on stderr.
  void keep(const Layout& layout);

 private:
  std::string path_;
  Layout saved_;  // as the settings file has it
};

class Workspace {
 public:
  // `scale`: screen points per design point (UiScale::scale).
  explicit Workspace(float scale = 1) : scale_(scale) {}

  const Layout& layout() const { return layout_; }
  // A layout to use from the next frame on (the settings file's; Panels > Reset the layout).
  void setLayout(const Layout& layout) {
    layout_ = layout;
    forceWidths_ = true;
  }

  // The menu bar's and the tool bar's height, from the style and font in use (screen points).
  double menuBarHeight() const;
  double toolBarHeight() const;
  // A column's width (screen points), and whether any panel is shown in it.
  double columnWidth(Edge edge) const;
  bool columnShown(Edge edge) const;
  // The area the bars and the columns leave for the canvas; with the panels hidden (Tab),
  // the whole window.
  ScreenRect freeArea(const ScreenSize& screen, bool panelsShown) const;

  // Draws both columns: for each shown panel, its header (a click folds or unfolds it; a
  // right click offers the other edge) and, when open, `contents(id)` under it.
  void drawColumns(const ScreenSize& screen, PanelRects& rects,
                   const std::function<void(PanelId)>& contents);
  // The Panels menu's items: each panel shown or not, all to one edge, the default layout.
  void drawMenuItems();
  // Where a panel's header was drawn last frame (for tests, and for a click that unfolds).
  ScreenRect headerRect(PanelId id) const { return headers_[static_cast<int>(id)]; }

 private:
  void drawColumn(Edge edge, const ScreenSize& screen, PanelRects& rects,
                  const std::function<void(PanelId)>& contents, bool force);
  float scale_;
  Layout layout_;
  bool forceWidths_ = true;  // the next frame sizes the columns from the layout
  std::array<ScreenRect, kPanelCount> headers_{};
};

}  // namespace wp
