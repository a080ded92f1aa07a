#include "app/help.h"

#include "app/method_panel.h"
#include "app/shortcuts.h"

#include <imgui.h>

#include <iterator>
#include <span>
#include <vector>

namespace wp {
namespace {

struct Row {
  const char* what;
  const char* does;
};

// Two columns, the first as wide as its longest entry.
void table(const char* id, std::span<const Row> rows) {
  if (!ImGui::BeginTable(id, 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV)) return;
  ImGui::TableSetupColumn("what", ImGuiTableColumnFlags_WidthFixed);
  ImGui::TableSetupColumn("does", ImGuiTableColumnFlags_WidthStretch);
  for (const Row& r : rows) {
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(r.what);
    ImGui::TableNextColumn();
    ImGui::TextWrapped("%s", r.does);
  }
  ImGui::EndTable();
}

constexpr Row kTools[] = {
    {"Paint", "lays water along the stroke; it beads into drops"},
    {"Push", "pushes the water out of the brush, to its rim"},
    {"Erase", "removes the water under the brush"},
    {"Dropper", "sets down one drop; hold longer for a larger one (up to the radius)"},
    {"Needle",
     "draws a line of drops out of a drop, longer the larger the needle: a line, a petal or a "
     "curl"},
    {"Beads", "Paint and Dropper: drops of the brush's size at even spacing along the stroke"},
    {"Symmetry", "the tool bar's last button: every tool mirrored, or turned 2 to 12 times"},
    {"Ink",
     "the colour well after the tools: the colour Paint and Dropper lay (white: clear water), "
     "a picker and the colours last painted with"},
};

// What the pointer and fingers do; the keys come from the shortcuts' table (shortcuts.h).
constexpr Row kPointer[] = {
    {"left drag", "paint with the tool (a stroke starts on open canvas only)"},
    {"fingers", "each finger paints; or pans and pinches (View panel)"},
    {"wheel", "brush radius"},
    {"Ctrl+wheel", "zoom about the pointer"},
    {"middle drag", "pan"},
    {"Shift+click", "a straight stroke from where the last one ended, with the tool"},
    {"Alt+click", "pick the colour of the water there into the brush (paints nothing)"},
    {"right click a panel's title", "move it to the other edge, or hide it (Panels menu: all)"},
    {"Escape in a dialog", "cancel it (a file dialog, the unsaved-changes question, a pop-up)"},
};

constexpr Row kFiles[] = {
    {"Save",
     "a painting file (.wpaint: JSON inside; .json paintings open too) keeps the water, the "
     "parameters and every panel's "
     "settings: it reopens exactly as it was, editable"},
    {"Autosave", "unsaved work is kept on the side; after a crash the app offers it back"},
    {"Import",
     "File > Import contour picture: its outlines become rows of drops, previewed "
     "before Apply"},
    {"Export", "File > Export PNG: the picture as drawn, at the canvas size or twice it"},
};

}  // namespace

void drawHelpWindow(bool* open, const std::function<void()>& inside) {
  if (!*open) return;
  const float em = ImGui::GetFontSize();
  ImGui::SetNextWindowSize(ImVec2(em * 38, em * 34), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowPos(ImGui::GetMainViewport()->GetCenter(), ImGuiCond_FirstUseEver,
                          ImVec2(0.5f, 0.5f));
  const bool expanded = ImGui::Begin("Help", open);
  inside();
  if (!expanded) {
    ImGui::End();
    return;
  }
  ImGui::TextWrapped(
      "Waterpaint simulates drops of water on a smooth sheet. Paint water, push it, erase "
      "it; it keeps moving while the simulation plays (Space), and beads, joins and splits "
      "as water does.");
  if (ImGui::CollapsingHeader("Tools", ImGuiTreeNodeFlags_DefaultOpen)) table("tools", kTools);
  if (ImGui::CollapsingHeader("Mouse, touch and keys", ImGuiTreeNodeFlags_DefaultOpen)) {
    std::vector<Row> rows(std::begin(kPointer), std::end(kPointer));
    for (const Shortcut& s : shortcuts()) rows.push_back({keysOf(s.command), s.does});
    table("keys", rows);
  }
  if (ImGui::CollapsingHeader("The method's parameters (Method panel)")) {
    ImGui::TextWrapped(
        "Each body of water is a set of particles. Bodies attract within d1 and merge within "
        "d2; inside a body, springs pull the particles to L2 apart. Hover a field for this "
        "text too.");
    for (int i = 0; i < kMethodFieldCount; ++i) {
      const auto field = static_cast<MethodField>(i);
      ImGui::BulletText("%s", methodFieldLabel(field));
      ImGui::Indent();
      ImGui::TextWrapped("%s", methodFieldEffect(field));
      ImGui::Unindent();
    }
  }
  if (ImGui::CollapsingHeader("Inks and drying (Inks panel)")) {
    ImGui::TextWrapped(
        "Water laid in a colour carries its ink. Touching water of different inks mixes "
        "them as paint does (blue and yellow make green); Bleed is how fast. Drying is how "
        "fast water exposed to the air dries, from the rims in, leaving its ink on the sheet "
        "as a stain; Dry now dries all of it at once (one undo step).");
  }
  if (ImGui::CollapsingHeader("Files")) table("files", kFiles);
  ImGui::End();
}

}  // namespace wp
