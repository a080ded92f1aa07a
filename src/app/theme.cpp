#include "app/theme.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>

namespace wp {
namespace {

// Where Debian (fonts-dejavu-core) and most other systems keep DejaVu Sans.
constexpr const char* kFontPaths[] = {
    "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/TTF/DejaVuSans.ttf",
    "/usr/share/fonts/dejavu/DejaVuSans.ttf",
    "/usr/local/share/fonts/DejaVuSans.ttf",
};

ImVec4 rgb(int r, int g, int b, float a = 1) {
  return ImVec4(static_cast<float>(r) / 255, static_cast<float>(g) / 255,
                static_cast<float>(b) / 255, a);
}

void setColours(ImGuiStyle& s) {
  // Charcoal panels, one muted blue-green accent (the water's), text a soft white: nothing
  // brighter or more saturated than the painting next to it.
  const ImVec4 panel = rgb(38, 40, 43), raised = rgb(52, 55, 59), high = rgb(66, 70, 75);
  const ImVec4 accent = rgb(92, 170, 196), accentDim = rgb(70, 128, 148);
  ImVec4* c = s.Colors;
  c[ImGuiCol_Text] = rgb(226, 228, 230);
  c[ImGuiCol_TextDisabled] = rgb(138, 143, 148);
  c[ImGuiCol_WindowBg] = rgb(38, 40, 43, 0.97f);
  c[ImGuiCol_ChildBg] = rgb(0, 0, 0, 0);
  c[ImGuiCol_PopupBg] = rgb(44, 46, 50, 0.99f);
  c[ImGuiCol_Border] = rgb(24, 25, 27, 0.9f);
  c[ImGuiCol_BorderShadow] = rgb(0, 0, 0, 0);
  c[ImGuiCol_FrameBg] = rgb(28, 30, 32);
  c[ImGuiCol_FrameBgHovered] = rgb(34, 37, 40);
  c[ImGuiCol_FrameBgActive] = rgb(30, 44, 50);
  c[ImGuiCol_TitleBg] = panel;
  c[ImGuiCol_TitleBgActive] = panel;
  c[ImGuiCol_TitleBgCollapsed] = panel;
  c[ImGuiCol_MenuBarBg] = rgb(32, 34, 36);
  c[ImGuiCol_ScrollbarBg] = rgb(0, 0, 0, 0);
  c[ImGuiCol_ScrollbarGrab] = raised;
  c[ImGuiCol_ScrollbarGrabHovered] = high;
  c[ImGuiCol_ScrollbarGrabActive] = accentDim;
  c[ImGuiCol_CheckMark] = accent;
  c[ImGuiCol_SliderGrab] = accentDim;
  c[ImGuiCol_SliderGrabActive] = accent;
  c[ImGuiCol_Button] = raised;
  c[ImGuiCol_ButtonHovered] = high;
  c[ImGuiCol_ButtonActive] = accentDim;
  c[ImGuiCol_Header] = rgb(46, 49, 53);
  c[ImGuiCol_HeaderHovered] = high;
  c[ImGuiCol_HeaderActive] = accentDim;
  c[ImGuiCol_Separator] = rgb(58, 61, 65);
  c[ImGuiCol_SeparatorHovered] = accentDim;
  c[ImGuiCol_SeparatorActive] = accent;
  c[ImGuiCol_ResizeGrip] = rgb(0, 0, 0, 0);
  c[ImGuiCol_ResizeGripHovered] = accentDim;
  c[ImGuiCol_ResizeGripActive] = accent;
  c[ImGuiCol_Tab] = raised;
  c[ImGuiCol_TabHovered] = high;
  c[ImGuiCol_TabActive] = accentDim;
  c[ImGuiCol_PlotHistogram] = accentDim;
  c[ImGuiCol_PlotHistogramHovered] = accent;
  c[ImGuiCol_TextSelectedBg] = rgb(70, 128, 148, 0.45f);
  c[ImGuiCol_NavHighlight] = accent;
  c[ImGuiCol_ModalWindowDimBg] = rgb(10, 10, 12, 0.45f);
}

}  // namespace

float displayScale(int display) {
  float dpi = 0;
  if (SDL_GetDisplayDPI(display, &dpi, nullptr, nullptr) == 0 && dpi > 0)
    return std::clamp(std::round(dpi / 96.f * 4) / 4, 1.f, 4.f);
  if (const char* gdk = std::getenv("GDK_SCALE"); gdk && *gdk) {
    char* end = nullptr;
    const float scale = std::strtof(gdk, &end);
    if (*end == '\0' && scale >= 1 && scale <= 4) return scale;
  }
  return 1;
}

UiScale uiScaleFor(SDL_Window* window, std::optional<float> override) {
  UiScale s;
  int w = 0, h = 0, pw = 0, ph = 0;
  SDL_GetWindowSize(window, &w, &h);
  SDL_GL_GetDrawableSize(window, &pw, &ph);
  if (w > 0 && pw > 0)
    s.pixels = std::clamp(static_cast<float>(pw) / static_cast<float>(w), 1.f, 4.f);
  if (override) {
    s.scale = std::clamp(*override, 0.5f, 4.f);
    return s;
  }
  // With pixels above 1 the system already scales points to pixels: points stay at 96.
  const int display = SDL_GetWindowDisplayIndex(window);
  if (display >= 0 && s.pixels == 1) s.scale = displayScale(display);
  return s;
}

std::string applyTheme(const UiScale& scale) {
  ImGuiStyle style;  // from ImGui's defaults, so that a second call does not scale twice
  setColours(style);
  style.WindowPadding = ImVec2(10, 8);
  style.FramePadding = ImVec2(7, 4);
  style.ItemSpacing = ImVec2(8, 6);
  style.ItemInnerSpacing = ImVec2(6, 4);
  style.IndentSpacing = 16;
  style.ScrollbarSize = 12;
  style.GrabMinSize = 10;
  style.WindowBorderSize = 1;
  style.PopupBorderSize = 1;
  style.FrameBorderSize = 0;
  style.WindowRounding = 6;
  style.ChildRounding = 4;
  style.FrameRounding = 4;
  style.PopupRounding = 6;
  style.ScrollbarRounding = 6;
  style.GrabRounding = 4;
  style.TabRounding = 4;
  style.WindowTitleAlign = ImVec2(0, 0.5f);
  style.WindowMenuButtonPosition = ImGuiDir_Right;  // the fold arrow out of the title's way
  style.ScaleAllSizes(scale.scale);
  ImGui::GetStyle() = style;

  ImGuiIO& io = ImGui::GetIO();
  io.Fonts->Clear();
  // Rasterised at the framebuffer's own resolution, drawn at 1 / pixels: sharp text.
  const float pixels = theme::kFontSize * scale.scale * scale.pixels;
  io.FontGlobalScale = 1 / scale.pixels;
  std::string used;
  for (const char* path : kFontPaths) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) continue;
    ImFontConfig config;
    config.OversampleH = 2;
    if (io.Fonts->AddFontFromFileTTF(path, pixels, &config)) {
      used = path;
      break;
    }
  }
  if (used.empty()) {
    ImFontConfig config;
    config.SizePixels = std::round(13 * scale.scale * scale.pixels);
    io.Fonts->AddFontDefault(&config);
  }
  return used;
}

}  // namespace wp
