#include "app/panels.h"

#include "app/render_panel.h"
#include "app/shortcuts.h"
#include "io/painting_file.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace wp {
namespace fs = std::filesystem;

// ---- the menu bar ---------------------------------------------------------------------

MenuChoice drawMenuBar(const MenuState& state, PanelRects& rects) {
  MenuChoice choice;
  if (!ImGui::BeginMainMenuBar()) return choice;
  rects.note();
  auto pick = [&](MenuCommand command) { choice.command = command; };
  if (ImGui::BeginMenu("File")) {
    if (ImGui::MenuItem("New", keysOf(KeyCommand::New))) pick(MenuCommand::New);
    if (ImGui::MenuItem("Open...", keysOf(KeyCommand::Open))) pick(MenuCommand::Open);
    if (ImGui::BeginMenu("Open Recent", !state.recentFiles.empty())) {
      for (const std::string& f : state.recentFiles) {
        if (ImGui::MenuItem(f.c_str())) {
          pick(MenuCommand::OpenRecent);
          choice.file = f;
        }
      }
      ImGui::EndMenu();
    }
    if (ImGui::MenuItem("Save", keysOf(KeyCommand::Save))) pick(MenuCommand::Save);
    if (ImGui::MenuItem("Save As...", keysOf(KeyCommand::SaveAs))) pick(MenuCommand::SaveAs);
    ImGui::Separator();
    if (ImGui::MenuItem("Export PNG (canvas size)...")) pick(MenuCommand::ExportPng);
    if (ImGui::MenuItem("Export PNG (twice the size)...")) pick(MenuCommand::ExportPngTwice);
    if (ImGui::MenuItem("Import contour picture...")) pick(MenuCommand::Import);
    ImGui::Separator();
    if (ImGui::MenuItem("Replay", nullptr, state.replaying, state.hasHistory || state.replaying))
      pick(MenuCommand::ToggleReplay);
    if (ImGui::MenuItem("Export time-lapse...", nullptr, false, state.hasHistory))
      pick(MenuCommand::ExportTimeLapse);
    ImGui::Separator();
    if (ImGui::MenuItem("Quit")) pick(MenuCommand::Quit);
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Edit")) {
    if (ImGui::MenuItem("Undo", keysOf(KeyCommand::Undo), false, state.undoCount > 0))
      pick(MenuCommand::Undo);
    if (ImGui::MenuItem("Redo", keysOf(KeyCommand::Redo), false, state.redoCount > 0))
      pick(MenuCommand::Redo);
    ImGui::Separator();
    if (ImGui::MenuItem("Dry now", nullptr, false, state.hasWater && !state.replaying))
      pick(MenuCommand::DryNow);
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Panels")) {
    state.workspace.drawMenuItems();
    ImGui::Separator();
    if (ImGui::MenuItem("Hide the panels", keysOf(KeyCommand::TogglePanels)))
      pick(MenuCommand::HidePanels);
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Help")) {
    if (ImGui::MenuItem("Shortcuts, tools and parameters", keysOf(KeyCommand::Help)))
      pick(MenuCommand::Help);
    ImGui::EndMenu();
  }
  ImGui::EndMainMenuBar();
  return choice;
}

// ---- the side panels ------------------------------------------------------------------

void drawSimulationPanel(SimThread& sim, bool replaying) {
  ImGui::BeginDisabled(replaying);  // the painting waits while the replay plays
  if (ImGui::Button("Step")) sim.requestSteps(1);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("One step of the method");
  double speed = sim.stepsPerSecond();
  if (ImGui::SliderScalar("steps/s", ImGuiDataType_Double, &speed, &kStepsPerSecondRange.lo,
                          &kStepsPerSecondRange.hi, "%.1f", ImGuiSliderFlags_Logarithmic)) {
    sim.setStepsPerSecond(speed);
  }
  int kind = sim.stepper() == StepperKind::Reference ? 0 : 1;
  const char* kinds[] = {"reference", "fast"};
  if (ImGui::Combo("stepper", &kind, kinds, 2))
    sim.setStepper(kind == 0 ? StepperKind::Reference : StepperKind::Fast);
  ImGui::EndDisabled();
}

MethodChoice drawMethodWindow(MethodEdit& method, const SimState& live, bool replaying) {
  MethodChoice choice;
  choice.apply = drawMethodPanel(method, live.params, choice.params) && !replaying;
  // The same gestures again under the parameters above: a new painting.
  ImGui::BeginDisabled(live.historyLength == 0 || replaying);
  choice.reflow = ImGui::Button("Re-flow the whole painting with these");
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip(
        "Replays every stroke and step from the start under these parameters,\n"
        "as a new untitled painting. The painting's file stays as it is.");
  return choice;
}

namespace {

ScreenRect lastItemRect() {
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  return ScreenRect{a.x, a.y, b.x, b.y};
}

void wrappedTooltip(const char* text) {
  if (!ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) return;
  ImGui::BeginTooltip();
  ImGui::PushTextWrapPos(ImGui::GetFontSize() * 28);
  ImGui::TextUnformatted(text);
  ImGui::PopTextWrapPos();
  ImGui::EndTooltip();
}

}  // namespace

InksChoice drawInksPanel(const SimState& live, bool replaying) {
  InksChoice choice;
  choice.params = live.params;
  ImGui::BeginDisabled(replaying);  // the painting waits while the replay plays
  struct Rate {
    const ParamInfo& info;  // its key is the slider's label
    SettingRange range;
    ScreenRect InksChoice::*rect;
  };
  const Rate rates[] = {
      {paramInfo(&Params::bleed), kBleedRange, &InksChoice::bleed},
      {paramInfo(&Params::drying), kDryingRange, &InksChoice::drying},
  };
  for (const Rate& r : rates) {
    double value = live.params.*r.info.member;
    const ImVec2 at = ImGui::GetCursorScreenPos();  // the slider's frame, not its label
    choice.*r.rect =
        ScreenRect{at.x, at.y, at.x + ImGui::CalcItemWidth(), at.y + ImGui::GetFrameHeight()};
    if (ImGui::SliderScalar(r.info.label, ImGuiDataType_Double, &value, &r.range.lo, &r.range.hi,
                            "%.2f /s")) {
      choice.params.*r.info.member = std::clamp(value, r.range.lo, r.range.hi);
      choice.apply = choice.params != live.params && validate(choice.params).empty();
    }
    wrappedTooltip(r.info.effect);
  }
  ImGui::BeginDisabled(live.water.empty());
  choice.dryNow = ImGui::Button("Dry now");
  choice.dryNowButton = lastItemRect();
  ImGui::EndDisabled();
  wrappedTooltip(
      "Dries all the water at once: its inks stay on the sheet as a stain, clear water "
      "leaves nothing. One undo step (Ctrl+Z gives the water back).");
  ImGui::EndDisabled();
  std::size_t inked = 0;
  for (const Pigment& p : live.water.pigment) inked += !isClear(p);
  ImGui::TextDisabled("%zu of %zu particles inked, %zu stain dots", inked, live.water.size(),
                      live.water.stain.size());
  ImGui::TextDisabled("The brush's colour: the tool bar's well");
  return choice;
}

void drawStatsPanel(const Stats& stats) {
  ImGui::Text("particles  %zu", stats.particles);
  ImGui::Text("regions    %zu", stats.regions);
  ImGui::Text("step       %llu", static_cast<unsigned long long>(stats.step));
  ImGui::Text("ms/step    %.2f", stats.msPerStep);
  if (stats.idle)
    ImGui::TextUnformatted("fps        idle");
  else
    ImGui::Text("fps        %.1f (%.1f ms)", stats.frameMs > 0 ? 1000.0 / stats.frameMs : 0.0,
                stats.frameMs);
  ImGui::Text("undo       %zu", stats.undoCount);
  // Which backend shades the water (waterpaint --shading), and on what: a software GL
  // such as llvmpipe is why Auto chose the CPU.
  ImGui::Text("shading    %s", stats.shading == Shading::Gpu ? "GPU" : "CPU");
  ImGui::TextWrapped("GL         %s", stats.glRenderer.c_str());
}

void drawViewPanel(ViewSettings& view, const ScreenSize& s, const ScreenRect& free,
                   const Canvas& canvas, bool& fingersNavigate, PressureScales& pressure) {
  double zoom = view.zoom;
  if (ImGui::SliderScalar("zoom", ImGuiDataType_Double, &zoom, &kZoomRange.lo, &kZoomRange.hi,
                          "%.2f", ImGuiSliderFlags_Logarithmic)) {
    zoomAt(view, s, Vec2((free.x0 + free.x1) * 0.5, (free.y0 + free.y1) * 0.5), zoom / view.zoom);
  }
  if (ImGui::Button("Fit to window")) fitToWindow(view, s, free, canvas);
  ImGui::Checkbox("particles by region", &view.showParticles);
  ImGui::Checkbox("fingers pan and pinch", &fingersNavigate);
  int scales = static_cast<int>(pressure);
  const char* choices[] = {"radius", "flow", "nothing"};
  if (ImGui::Combo("pressure scales", &scales, choices, 3))
    pressure = static_cast<PressureScales>(scales);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("A pen's or finger's pressure, where the touch device reports one");
  ImGui::TextDisabled("Ctrl+wheel zoom, middle drag pan");
}

PictureChoice drawRenderWindow(SheetSettings& sheet, RenderSettings& render, ViewSettings& view,
                               const std::string& paintingPath) {
  PictureChoice choice = PictureChoice::None;
  // Right under the underlay's name: whether it travels with the painting.
  renderPanel(sheet, render, view, [&] {
    if (sheet.picture) {
      ImGui::TextWrapped(
          "Embedded in the painting (%s, %.0f KB): it goes wherever the "
          "painting goes.",
          sheet.picture->type == "png" ? "PNG" : "JPEG",
          static_cast<double>(sheet.picture->bytes.size()) / 1024.0);
      if (ImGui::Button("Link to the file")) choice = PictureChoice::Link;
    } else {
      std::error_code ec;
      const auto bytes = fs::file_size(resolveUnderlay(paintingPath, sheet.underlay), ec);
      ImGui::TextWrapped(
          "Linked to its file (%s): send the file with the painting, or "
          "embed it.",
          ec ? "not there" : (std::to_string(bytes / 1024) + " KB").c_str());
      if (ImGui::Button("Embed the picture")) choice = PictureChoice::Embed;
    }
  });
  return choice;
}

// ---- panels that come and go ----------------------------------------------------------

namespace {

// The import's method: an outline drawing's lines, or a photo's edges.
bool importModeChoice(SeedOptions& o) {
  bool changed = false;
  int mode = o.mode == SeedMode::Edges ? 1 : 0;
  changed |= ImGui::RadioButton("outline drawing", &mode, 0);
  ImGui::SameLine();
  changed |= ImGui::RadioButton("photo (edges)", &mode, 1);
  o.mode = mode == 1 ? SeedMode::Edges : SeedMode::Outline;
  return changed;
}

// An outline drawing's options: its threshold, its filled areas and which lines are ink.
bool outlineOptions(SeedOptions& o, const ContourImport& import) {
  bool changed = false;
  bool automatic = o.threshold < 0;
  if (ImGui::Checkbox("automatic threshold", &automatic)) {
    o.threshold = automatic ? -1 : std::max(0, import.preview().threshold);
    changed = true;
  }
  if (!automatic) changed |= ImGui::SliderInt("threshold", &o.threshold, 0, 254);
  if (import.preview().lightEvened)
    ImGui::TextDisabled(
        "uneven light evened out first: the threshold is a grey of the\n"
        "picture with its paper made white everywhere");
  // Filled areas (a silhouette, a logo): their outline where the ink is wide, or forced.
  int fill = static_cast<int>(o.fill);
  ImGui::TextUnformatted("filled areas:");
  ImGui::SameLine();
  changed |= ImGui::RadioButton("auto", &fill, static_cast<int>(SeedFill::Auto));
  ImGui::SameLine();
  changed |= ImGui::RadioButton("outline", &fill, static_cast<int>(SeedFill::Outline));
  ImGui::SameLine();
  changed |= ImGui::RadioButton("centre lines", &fill, static_cast<int>(SeedFill::Skeleton));
  o.fill = static_cast<SeedFill>(fill);
  bool light = o.polarity == LinePolarity::LightOnDark;
  if (ImGui::Checkbox("light lines on dark", &light)) {
    o.polarity = light ? LinePolarity::LightOnDark : LinePolarity::Auto;
    changed = true;
  }
  return changed;
}

// Where the particles go: fitted into the canvas, or at a scale and position of their own
// (starting from where the fit put them).
bool placementOptions(SeedOptions& o, const ContourImport& import) {
  bool changed = false;
  bool fit = o.placement.fit;
  if (ImGui::Checkbox("fit into the canvas", &fit)) {
    o.placement.fit = fit;
    if (!fit) {
      o.placement.scale = import.preview().scale;
      o.placement.offset = import.preview().offset;
    }
    changed = true;
  }
  if (!o.placement.fit) {
    const double minScale = 0.05, maxScale = 20;
    changed |= ImGui::SliderScalar("scale", ImGuiDataType_Double, &o.placement.scale, &minScale,
                                   &maxScale, "%.3f", ImGuiSliderFlags_Logarithmic);
    float offset[2] = {static_cast<float>(o.placement.offset.x()),
                       static_cast<float>(o.placement.offset.y())};
    if (ImGui::DragFloat2("position", offset, 1.0f)) {
      o.placement.offset = Vec2(offset[0], offset[1]);
      changed = true;
    }
  }
  return changed;
}

// What the preview holds (or why there is none), then Apply and Cancel (`open` false).
ImportChoice importButtons(const ContourImport& import, bool& open) {
  ImportChoice choice = ImportChoice::None;
  if (!import.error().empty()) {
    ImGui::TextColored(ImVec4(1, 0.45f, 0.4f, 1), "%s", import.error().c_str());
  } else {
    ImGui::Text("%zu particles on %zu lines", import.preview().particleCount(),
                import.preview().lines.size());
  }
  ImGui::BeginDisabled(import.preview().particleCount() == 0);
  if (ImGui::Button("Apply")) choice = ImportChoice::Apply;
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (ImGui::Button("Cancel")) open = false;
  return choice;
}

}  // namespace

ImportChoice drawImportPanel(ContourImport& import, const ScreenRect& free, PanelRects& rects) {
  ImportChoice choice = ImportChoice::None;
  const float em = ImGui::GetFontSize();
  ImGui::SetNextWindowPos(
      ImVec2(static_cast<float>(free.x0) + em, static_cast<float>(free.y0) + em),
      ImGuiCond_Appearing);
  bool open = true;
  if (ImGui::Begin("Import contour picture", &open, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::TextUnformatted(fs::path(import.path()).filename().string().c_str());
    SeedOptions& o = import.options;
    bool changed = false;
    changed |= ImGui::SliderScalar("spacing", ImGuiDataType_Double, &o.spacing,
                                   &kImportSpacingRange.lo, &kImportSpacingRange.hi, "%.1f");
    changed |= importModeChoice(o);
    if (o.mode == SeedMode::Outline) {
      changed |= outlineOptions(o, import);
    } else {
      const double minStrength = 5, maxStrength = 200;
      changed |= ImGui::SliderScalar("edge strength", ImGuiDataType_Double, &o.edgeStrength,
                                     &minStrength, &maxStrength, "%.0f");
    }
    changed |= placementOptions(o, import);
    ImGui::Checkbox("keep the picture under the water", &import.keepAsUnderlay);
    if (changed) import.update();
    choice = importButtons(import, open);
  }
  rects.note();
  ImGui::End();
  if (!open && choice == ImportChoice::None) choice = ImportChoice::Cancel;
  return choice;
}

void drawImportPreview(const ContourImport& import, const ViewSettings& view,
                       const ScreenSize& screen, double particleRadius) {
  // Small dots are squares and larger ones octagons: on llvmpipe every triangle costs about
  // half a microsecond before it fills a pixel, and ImGui's own circles of 12 or more
  // segments made 3,500 dots cost 20 ms a frame.
  ImDrawList* draw = ImGui::GetBackgroundDrawList();
  const float r = static_cast<float>(std::max(1.5, particleRadius * view.zoom));
  const ImU32 colour = IM_COL32(30, 110, 220, 200);
  for (const SeedLine& line : import.preview().lines) {
    for (const Vec2& c : line.particles) {
      const Vec2 p = canvasToScreen(view, screen, c);
      const ImVec2 at(static_cast<float>(p.x()), static_cast<float>(p.y()));
      if (r <= 3.0f)
        draw->AddRectFilled(ImVec2(at.x - r, at.y - r), ImVec2(at.x + r, at.y + r), colour);
      else
        draw->AddCircleFilled(at, r, colour, 8);
    }
  }
}

ReplayChoice drawReplayPanel(ReplayPlayer& r, const ScreenRect& free, PanelRects& rects) {
  ReplayChoice choice;
  const float em = ImGui::GetFontSize();
  ImGui::SetNextWindowPos(ImVec2(static_cast<float>((free.x0 + free.x1) * 0.5),
                                 static_cast<float>(free.y1) - em * 0.7f),
                          ImGuiCond_Always, ImVec2(0.5f, 1));
  ImGui::SetNextWindowSize(ImVec2(std::min(em * 35, static_cast<float>(free.width())), 0));
  if (ImGui::Begin("Replay", nullptr, ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoMove)) {
    const bool atEnd = r.tick() >= r.totalTicks();
    if (ImGui::Button(r.playing ? "Pause (Space)" : atEnd ? "Play again" : "Play (Space)")) {
      if (!r.playing && atEnd) r.seek(0);
      r.playing = !r.playing;
    }
    ImGui::SameLine();
    const double minSpeed = 1, maxSpeed = 50;
    ImGui::SetNextItemWidth(em * 10);
    ImGui::SliderScalar("speed", ImGuiDataType_Double, &r.speed, &minSpeed, &maxSpeed, "%.0fx",
                        ImGuiSliderFlags_Logarithmic);
    ImGui::SameLine();
    if (ImGui::Button("Leave (Esc)")) {
      choice.leave = true;  // the player goes: nothing more of it is drawn
      rects.note();
      ImGui::End();
      return choice;
    }
    std::uint64_t tick = r.tick();
    const std::uint64_t zero = 0, total = r.totalTicks();
    ImGui::SetNextItemWidth(-1);
    if (ImGui::SliderScalar("##when", ImGuiDataType_U64, &tick, &zero, &total, "tick %llu")) {
      r.seek(tick);
    }
    ImGui::Text("step %llu, %zu particles", static_cast<unsigned long long>(r.step()),
                r.water().size());
    ImGui::SameLine();
    choice.exportTimeLapse = ImGui::Button("Export time-lapse...");
  }
  rects.note();
  ImGui::End();
  return choice;
}

void drawBrushOutline(const BrushSettings& brush, const ViewSettings& view, const Vec2& at) {
  const float r = static_cast<float>(brush.radius * view.zoom);
  ImU32 color = IM_COL32(40, 90, 200, 220);  // paint, dropper: the water's blue
  if (brush.tool == Tool::Erase) color = IM_COL32(220, 70, 60, 220);
  if (brush.tool == Tool::Push) color = IM_COL32(240, 170, 40, 220);
  if (brush.tool == Tool::Needle) color = IM_COL32(150, 60, 190, 220);
  const ImVec2 c(static_cast<float>(at.x()), static_cast<float>(at.y()));
  ImDrawList* d = ImGui::GetBackgroundDrawList();
  d->AddCircle(c, r, color, 0, 1.5f);
  if (brush.tool == Tool::Needle || brush.tool == Tool::Dropper)
    d->AddCircleFilled(c, 2.0f, color);  // their point
}

void drawDropPreview(const Vec2& at, double radius) {
  const ImVec2 c(static_cast<float>(at.x()), static_cast<float>(at.y()));
  const float r = std::max(2.0f, static_cast<float>(radius));
  ImDrawList* d = ImGui::GetBackgroundDrawList();
  d->AddCircleFilled(c, r, IM_COL32(60, 140, 210, 70), 48);
  d->AddCircle(c, r, IM_COL32(40, 90, 200, 220), 48, 1.5f);
}

void drawSymmetryGuides(const Symmetry& s, const ViewSettings& view, const ScreenSize& screen) {
  if (s.kind == Symmetry::Kind::None) return;
  const Vec2 c = canvasToScreen(view, screen, s.center);
  const ImVec2 at(static_cast<float>(c.x()), static_cast<float>(c.y()));
  const float reach = static_cast<float>(screen.width + screen.height);
  const ImU32 colour = IM_COL32(70, 130, 170, 90);
  ImDrawList* d = ImGui::GetBackgroundDrawList();
  auto line = [&](double angle, bool both) {
    const ImVec2 u(static_cast<float>(std::cos(angle)), static_cast<float>(std::sin(angle)));
    const float back = both ? reach : 0;
    d->AddLine(ImVec2(at.x - u.x * back, at.y - u.y * back),
               ImVec2(at.x + u.x * reach, at.y + u.y * reach), colour, 1.0f);
  };
  if (s.kind == Symmetry::Kind::Mirror) {
    if (s.axes != Symmetry::Axes::Horizontal) line(kPi / 2, true);  // the vertical line
    if (s.axes != Symmetry::Axes::Vertical) line(0, true);
  } else {
    for (int k = 0; k < s.folds; ++k) line(-kPi / 2 + 2 * kPi * k / s.folds, false);
  }
  d->AddCircle(at, 5, colour, 16, 1.5f);
}

}  // namespace wp
