// A painting and how it looks and feels: the painting (canvas, parameters, water, step
// count, history) and the settings that make it look and feel as it did when it was saved
// — the sheet, the renderer, the brush and the view. Plain structs with defaults, used by
// the renderer, the app, the command line and the file format alike; the file format
// (io/painting_file.cpp) reads and writes every field listed in its `visit` tables.
#pragma once

#include "model/picture_placement.h"
#include "sim/brush.h"
#include "sim/history.h"
#include "sim/painting.h"

#include <algorithm>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

namespace wp {

struct Rgb {
  float r = 0, g = 0, b = 0;
  bool operator==(const Rgb&) const = default;
};

// A picture carried inside the painting (SheetSettings::picture): the picture file's own
// bytes, PNG or JPEG, exactly as they were, so that a painting sent alone shows its picture.
// Never changed once made: every copy of the settings (the renderer's frame, the autosave,
// an undo step) shares the one.
struct EmbeddedPicture {
  std::string type;  // "png" or "jpeg" (pictureFileType)
  std::string bytes;
  std::uint64_t hash = 0;  // FNV-1a, 64 bits, of the bytes (pictureHash): kept in the file
};

// "png" or "jpeg" from a file's first bytes (the signature), or empty for anything else.
inline std::string_view pictureFileType(std::string_view bytes) {
  if (bytes.substr(0, 8) == std::string_view("\x89PNG\r\n\x1a\n", 8)) return "png";
  if (bytes.substr(0, 3) == std::string_view("\xff\xd8\xff", 3)) return "jpeg";
  return {};
}

inline std::uint64_t pictureHash(std::string_view bytes) {
  std::uint64_t h = 14695981039346656037ull;
  for (const char c : bytes) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  return h;
}

// A shared EmbeddedPicture, or none; two are equal when they hold the same bytes.
struct PictureRef {
  std::shared_ptr<const EmbeddedPicture> p;
  explicit operator bool() const { return p != nullptr; }
  const EmbeddedPicture* operator->() const { return p.get(); }
  bool operator==(const PictureRef& o) const {
    return p == o.p ||
           (p && o.p && p->hash == o.p->hash && p->type == o.p->type && p->bytes == o.p->bytes);
  }
};

// The file `bytes` of a `type` (pictureFileType) as a picture to carry, its hash worked out:
// the one way an EmbeddedPicture is made (a file read, a painting file's field).
inline PictureRef carryPicture(std::string_view type, std::string bytes) {
  auto picture = std::make_shared<EmbeddedPicture>();
  picture->type = type;
  picture->hash = pictureHash(bytes);
  picture->bytes = std::move(bytes);
  return PictureRef{std::move(picture)};
}

// The sheet the water lies on, and an optional image under the water.
struct SheetSettings {
  Rgb color{0.9f, 0.89f, 0.86f};  // a warm off-white, which lets the light clear water focuses show
  float texture = 0.35f;          // strength of the sheet's grain, 0 (flat) to 1
  std::string underlay;           // path of an image drawn under the water; empty: none
  // The picture itself, carried in the painting: drawn instead of the file `underlay`
  // names (which stays the picture's name, and the file to link to again).
  PictureRef picture;
  float underlayOpacity = 0.5f;  // 0 to 1
  // Where the underlay lies: canvas units per picture pixel and the canvas position of its
  // top-left corner; a scale of 0 fits it into the canvas (fitPicture in sim/painting.h).
  // An imported contour picture stays exactly under the particles seeded from it.
  double underlayScale = 0.0;
  double underlayX = 0.0, underlayY = 0.0;
  bool operator==(const SheetSettings&) const = default;
};

// The ranges of the settings a user sets, one table for the panels' sliders and the file
// reader (src/io/painting_file.cpp). The reader refuses a number outside the 0-to-1 ranges
// and the drop size's; it clamps the others into theirs, so files of older versions,
// which accepted refraction and highlight up to 10 and a zoom of 1/64 to 64, still open.
struct SettingRange {
  double lo, hi;
};
inline constexpr SettingRange kUnitRange{0.0, 1.0};  // texture, opacities, tint, shadow
inline constexpr SettingRange kRefractionRange{0.0, 4.0};
inline constexpr SettingRange kHighlightRange{0.0, 3.0};  // RenderSettings::specular
inline constexpr SettingRange kSkyRange{0.0, 20.0};       // RenderSettings::sky
inline constexpr SettingRange kDropSizeRange{0.25, 5.0};
inline constexpr SettingRange kZoomRange{0.05, 40.0};        // screen pixels per canvas unit
inline constexpr SettingRange kLightHeightRange{5.0, 89.0};  // degrees above the sheet
// The app's own settings, not in files: the simulation's speed (steps a second) and the
// spacing of the water laid from a contour picture (canvas units between drops).
inline constexpr SettingRange kStepsPerSecondRange{0.5, 240.0};
inline constexpr SettingRange kImportSpacingRange{2.0, 40.0};

// How water is drawn. The renderer owns the meaning of each field.
struct RenderSettings {
  float lightX = -0.4f, lightY = -0.6f, lightZ = 0.7f;  // direction towards the light
  Rgb tint{0.55f, 0.75f, 0.95f};                        // colour of the water
  float tintStrength = 0.0f;                            // 0 (clear) to 1 (opaque tint)
  float refraction = 1.0f;  // how far the sheet is bent through the water
  float specular = 1.0f;    // brightness of the highlight
  float shadow = 0.5f;      // darkness of the contact shadow
  // How bright the sky or room the water mirrors is, times a white sheet's light: it is
  // what makes drops on a dark sheet bright domes and gives them a faint sheen on white.
  // 5: the light of the photo of drops on a leaf (docs/rendering.md, "Optics").
  float sky = 5.0f;
  // Radius of the water one particle holds, in particle radii (Params::particleRadius):
  // a drop of n particles covers n times the area of one (radius × √n).
  // 1.15: a drop covers about the area its water covered as painted ((2 rp)² a particle).
  float dropSize = 1.15f;
  bool operator==(const RenderSettings&) const = default;
};

// The app's tools: the three brush modes, the dropper (one drop of the size held down,
// laid as paint samples: sim/brush.h, dropPoints) and the needle (BrushMode::Pull). Their
// names are the painting file's "tool".
enum class Tool { Paint, Push, Erase, Dropper, Needle };
inline constexpr Tool kTools[] = {Tool::Paint, Tool::Push, Tool::Erase, Tool::Dropper,
                                  Tool::Needle};
inline const char* toolName(Tool t) {
  switch (t) {
    case Tool::Paint: return "paint";
    case Tool::Push: return "push";
    case Tool::Erase: return "erase";
    case Tool::Dropper: return "drop";
    case Tool::Needle: return "pull";
  }
  return "paint";
}
inline std::optional<Tool> parseTool(std::string_view name) {
  for (Tool t : kTools) {
    if (name == toolName(t)) return t;
  }
  return std::nullopt;
}
// The brush mode of a tool's samples (the dropper's are paint samples).
inline BrushMode brushModeOf(Tool t) {
  switch (t) {
    case Tool::Paint:
    case Tool::Dropper: return BrushMode::Paint;
    case Tool::Push: return BrushMode::Push;
    case Tool::Erase: return BrushMode::Erase;
    case Tool::Needle: return BrushMode::Pull;
  }
  return BrushMode::Paint;
}

struct BrushSettings {
  Tool tool = Tool::Paint;
  double radius = 12.0;  // canvas units
  double flow = 1.0;     // how much water a paint stroke releases (stroke.h: the lattice)
  Symmetry symmetry;     // every tool's, saved with the painting (version 5 when set)
  // Paint and Dropper: a beaded line, drops of the brush's disc every `beadSpacing` canvas
  // units along the stroke (0: off). A way of laying water, not part of the painting: not
  // saved (the drops are in its history).
  double beadSpacing = 0;  // 0 (no beads) or within kBeadSpacingRange
  // Paint and Dropper: the colour of the water laid, as it looks at a usual drop's
  // thickness (model/ink.h); white is clear water.
  Rgb ink{1.0f, 1.0f, 1.0f};
  bool operator==(const BrushSettings&) const = default;
};

// BrushSettings::beadSpacing's slider, in canvas units.
inline constexpr SettingRange kBeadSpacingRange{2.0, 400.0};

// The Inks panel's sliders for Params::bleed and Params::drying: the method's table's.
inline constexpr SettingRange kBleedRange{paramInfo(&Params::bleed).lo,
                                          paramInfo(&Params::bleed).hi};
inline constexpr SettingRange kDryingRange{paramInfo(&Params::drying).lo,
                                           paramInfo(&Params::drying).hi};

// The brush's radius and flow, in one range each for the Brush panel's sliders, the wheel
// and [ ], the strokes, and painting files. A file may hold a value outside them (versions
// before these ranges were shared accepted radius 0.5 to 1000 and flow 0.01 to 100): it
// still opens, with the value clamped into the range (clampBrushRadius, clampBrushFlow), so that
// every brush the app holds is one its sliders can show. What is clamped is only how the brush
// starts out; the water and its history are as they were painted.
inline constexpr double kMinBrushRadius = 1.0, kMaxBrushRadius = 400.0;  // canvas units
inline constexpr double kMinBrushFlow = 0.1, kMaxBrushFlow = 4.0;

inline double clampBrushRadius(double radius) {
  return std::clamp(radius, kMinBrushRadius, kMaxBrushRadius);
}
inline double clampBrushFlow(double flow) {
  return std::clamp(flow, kMinBrushFlow, kMaxBrushFlow);
}
// A larger or smaller brush ([ and ], the wheel), within its range.
inline void scaleBrushRadius(BrushSettings& brush, double factor) {
  brush.radius = clampBrushRadius(brush.radius * factor);
}

struct ViewSettings {
  double zoom = 1.0;       // screen pixels per canvas unit
  double centerX = 640.0;  // canvas point at the centre of the window
  double centerY = 400.0;
  bool showParticles = false;  // debug view: particles coloured by region
  bool showWater = true;       // false with showParticles: the particles instead of the water
  bool operator==(const ViewSettings&) const = default;
};

// The zoom at which the whole canvas just fits within width x height (screen pixels or
// points): the one fit of a canvas into a space, for the window (app/view.h: fitToWindow,
// with a margin) and for an export (render_image.h: fitCanvasView, edge to edge).
inline double fittingZoom(const Canvas& canvas, double width, double height) {
  return std::min(width / canvas.width, height / canvas.height);
}

struct Document {
  Painting painting;
  // How the painting was made: replaying it from its start gives `painting.water` (bit for
  // bit), its parameters and its step.
  // With no events it is just where it starts (painting files without a history, a new
  // or seeded painting): historyOf gives it in full.
  PaintingHistory history;
  SheetSettings sheet;
  RenderSettings render;
  BrushSettings brush;
  ViewSettings view;
};

// The document's history; one with no events starts at the document's painting.
inline PaintingHistory historyOf(const Document& d) {
  if (!d.history.events.empty()) return d.history;
  return historyStartingAt(d.painting.water, d.painting.params, d.painting.step);
}

}  // namespace wp
