// Seeding a painting from a contour picture (the patent's way to start a painting): a
// particle every `spacing` along the middle of each drawn line, each in a region of its own.
//
// The pipeline: grey (an unevenly lit scan evened out) -> lines (a threshold for outline
// drawings, Canny edges for photos) ->
// filled areas hollowed to their outlines (SeedFill) -> one-pixel centre lines -> polylines (open
// lines and loops; junctions joined straight on)
// -> particles evenly along each polyline -> the picture fitted into the canvas.
// The result is plain data, so an app can preview it over the picture and apply it later.
#pragma once

#include "seed/grey_image.h"
#include "sim/painting.h"

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace wp {

enum class SeedMode {
  Outline,  // a drawing: lines of ink on paper, any thickness
  Edges,    // a photo: the edges between lighter and darker parts become the lines
};

enum class LinePolarity {
  Auto,  // the lines are whichever side of the threshold covers less of the picture
  DarkOnLight,
  LightOnDark,
};

// What a filled area of ink (a silhouette, a logo, a thick blot) seeds.
enum class SeedFill {
  Auto,      // its outline where the ink is locally wider than 3 spacings, else centre lines
  Outline,   // the outline of all the ink, thin lines included (each gets both its sides)
  Skeleton,  // centre lines everywhere, filled areas too (a stick figure)
};

// Its name on the command line and in the figures `seed` prints ("auto", "outline",
// "skeleton"), and back; nullopt for an unknown name.
const char* seedFillName(SeedFill fill);
std::optional<SeedFill> parseSeedFill(std::string_view name);

// Where the picture goes on the canvas. Canvas point = offset + scale * picture point, in
// canvas units, picture points in pixels (pixel (x, y) has its centre at (x+0.5, y+0.5)).
struct SeedPlacement {
  bool fit = true;     // fit the whole picture into the canvas, centred, keeping its aspect
  double scale = 1.0;  // used when fit is false
  Vec2 offset = Vec2(0, 0);
};

struct SeedOptions {
  // S: distance between neighbouring particles, canvas units. 5 lies between L2 and d2 at
  // the default parameters: neighbours merge at once and, with S8 within d2, a line stays
  // a line (at S = L2 bends bead into drops; beyond d2 the inside of a line never closes
  // up, its pulls cancel, and it stays a row of dots).
  double spacing = 5.0;
  SeedMode mode = SeedMode::Outline;
  LinePolarity polarity = LinePolarity::Auto;
  int threshold = -1;  // Outline: grey level 0..254 (line side <= T for dark lines); -1: Otsu
  SeedFill fill = SeedFill::Auto;  // Outline: filled areas as outlines or centre lines
  // Edges: a step between parts of about this many grey levels is an edge (Canny's upper
  // threshold; the lower one is half of it). Larger: fewer, stronger edges.
  double edgeStrength = 30.0;
  // Lines (whole centre lines, before they are cut at junctions) shorter than this, in
  // canvas units, are dropped as specks. Negative: automatic, S for outlines, 3 S for edges.
  double minLineLength = -1.0;
  Canvas canvas;  // the canvas the placement fits into
  SeedPlacement placement;
};

// One row of particles along one line, in order, in canvas units.
struct SeedLine {
  std::vector<Vec2> particles;
  bool closed = false;  // a ring: the last particle neighbours the first
};

struct SeedResult {
  std::vector<SeedLine> lines;
  double scale = 1.0;  // the placement used (after fitting)
  Vec2 offset = Vec2(0, 0);
  int threshold = -1;       // the grey threshold used (Outline), -1 for Edges
  bool lightLines = false;  // the lines were lighter than the ground (Outline)
  // The paper's uneven light was evened out before the threshold (Outline): the threshold
  // is a grey of the evened picture, not of the picture as it is.
  bool lightEvened = false;

  std::size_t particleCount() const;
};

// Empty when the options are usable; otherwise one sentence saying what is wrong.
std::string validate(const SeedOptions& options);

// Seeds from a picture. On failure (bad options, a picture with no lines at all) returns
// false with one sentence in `error` and leaves `out` untouched.
//
// Guarantees, in picture pixels: particles lie on the middle of the drawn lines; each
// stands for S of line, so a line of length L gets n = round(L / S) particles: on an open
// line exactly S apart along it, centred (its ends S/4 to 3S/4 beyond the first and last),
// on a ring L / n apart all the way round, closure included; where lines meet, no two
// particles are closer than S/2.
bool seedFromImage(const GreyImage& image, const SeedOptions& options, SeedResult& out,
                   std::string& error);

// The seeded particles as water, line by line, each in a region of its own (as the method
// starts: S7 merges them once they touch); appendWater (sim/history.h) adds it to a painting.
Particles seedWater(const SeedResult& seed);

}  // namespace wp
