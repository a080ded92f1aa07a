// The app's panels and its menu bar, in one unit: each is drawn (Dear ImGui) from the state
// it is handed and says what the user asked for; the App does it (README.md, "Panels").
// Settings that a widget edits in place (the brush, the view, the render settings, the
// simulation's speed) are edited here directly.
#pragma once

#include "app/contour_import.h"
#include "app/method_panel.h"
#include "app/panel_rects.h"
#include "app/pointer_input.h"
#include "app/sim_thread.h"
#include "app/view.h"
#include "app/workspace.h"
#include "model/document.h"
#include "render/water_renderer.h"
#include "replay/replay_player.h"

#include <imgui.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace wp {

// ---- the menu bar ---------------------------------------------------------------------

enum class MenuCommand {
  None,
  New,
  Open,
  OpenRecent,  // MenuChoice::file
  Save,
  SaveAs,
  ExportPng,       // at the canvas size
  ExportPngTwice,  // at twice the size
  Import,          // a contour picture
  ToggleReplay,    // File > Replay: start it, or leave it
  ExportTimeLapse,
  Quit,
  Undo,
  Redo,
  DryNow,  // Edit > Dry now, as the Inks panel's button
  Help,
  HidePanels,  // Tab
};
struct MenuChoice {
  MenuCommand command = MenuCommand::None;
  std::string file;  // OpenRecent's
};
struct MenuState {
  const std::vector<std::string>& recentFiles;
  Workspace& workspace;     // the Panels menu
  bool hasHistory = false;  // the painting has something to replay
  bool replaying = false;
  std::size_t undoCount = 0, redoCount = 0;
  bool hasWater = false;  // Dry now has something to dry
};
MenuChoice drawMenuBar(const MenuState& state, PanelRects& rects);

// ---- the docked panels' contents (workspace.h docks and folds them) -------------------

// Simulation: a single step, speed, stepper; disabled while `replaying` (the painting
// waits). Play and pause are on the tool bar.
void drawSimulationPanel(SimThread& sim, bool replaying);
// Method: the method's parameters (method_panel.h) and the re-flow button.
struct MethodChoice {
  bool apply = false;  // `params` hold a valid edit
  Params params;
  bool reflow = false;  // "Re-flow the whole painting with these"
};
MethodChoice drawMethodWindow(MethodEdit& method, const SimState& live, bool replaying);
// Inks: the rates of bleed and drying (their ranges kBleedRange and kDryingRange, applied
// as the Method panel's edits are: `params` are the live ones with the new rate) and Dry
// now; disabled while `replaying`. Where its widgets were drawn, for the tests' clicks.
struct InksChoice {
  bool apply = false;  // `params` hold a new bleed or drying rate
  Params params;
  bool dryNow = false;
  ScreenRect bleed, drying, dryNowButton;
};
InksChoice drawInksPanel(const SimState& live, bool replaying);
// Stats: particles, regions, step, ms per step, frames per second ("idle" while the app
// waits for input), undo steps, the renderer's backend and the GL it runs on.
struct Stats {
  std::size_t particles = 0, regions = 0;
  std::uint64_t step = 0;
  double msPerStep = 0;
  bool idle = false;
  double frameMs = 0;
  std::size_t undoCount = 0;
  Shading shading = Shading::Cpu;
  std::string glRenderer;  // GL_RENDERER
};
void drawStatsPanel(const Stats& stats);
// View: zoom (about the free area's centre), fit into the free area, particles by region,
// `fingersNavigate` (fingers pan and pinch instead of painting), and what pressure scales.
void drawViewPanel(ViewSettings& view, const ScreenSize& screen, const ScreenRect& free,
                   const Canvas& canvas, bool& fingersNavigate, PressureScales& pressure);
// Render: the renderer's settings (app/render_panel.h); and the picture under the
// water: carried inside the painting or linked to its file, with its size, and the button
// that changes which (what the user asked for is returned).
enum class PictureChoice { None, Embed, Link };
PictureChoice drawRenderWindow(SheetSettings& sheet, RenderSettings& render, ViewSettings& view,
                               const std::string& paintingPath);

// ---- panels that come and go ----------------------------------------------------------

// The Import panel, while `import` is active.
enum class ImportChoice { None, Apply, Cancel };
ImportChoice drawImportPanel(ContourImport& import, const ScreenRect& free, PanelRects& rects);
// The preview of an active import: every particle that Apply would add, over the canvas.
void drawImportPreview(const ContourImport& import, const ViewSettings& view,
                       const ScreenSize& screen, double particleRadius);

// The Replay panel: play, speed, leave, the scrubber, export.
struct ReplayChoice {
  bool leave = false;
  bool exportTimeLapse = false;
};
ReplayChoice drawReplayPanel(ReplayPlayer& replay, const ScreenRect& free, PanelRects& rects);

// The brush's outline at screen point `at`, coloured by its tool.
void drawBrushOutline(const BrushSettings& brush, const ViewSettings& view, const Vec2& at);
// The dropper held down: a filled circle of the size the drop will have.
void drawDropPreview(const Vec2& at, double radius);
// Faint guides of the brush's symmetry over the canvas: the mirror lines, or one spoke a
// fold, through its centre.
void drawSymmetryGuides(const Symmetry& symmetry, const ViewSettings& view,
                        const ScreenSize& screen);

}  // namespace wp
