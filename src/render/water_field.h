// The renderer's CPU half, no GL here: the bodies of water and their kernel splats
// (buildBodies, buildSplats), and the water's surface height worked out from the splats
// (WaterField). The renderer's passes (water_renderer.cpp) draw what this computes.
//
// Each splat adds the smooth compact kernel w·(1 − r²/R²)³ (and w·h·kernel, so that the
// field's height-weighted mean gives the water's height) into one field: where the
// splats of two bodies of water (regions) overlap, they run together as one surface,
// with a neck between them, as touching water does; where they do not, the sheet shows
// between them.
//
// Why the CPU: llvmpipe pays about 0.5 µs per point sprite before it fills a pixel, so
// 20,000 splats cost 10 ms as points, and under 2 ms summed here.
#pragma once

#include "sim/particles.h"

#include <algorithm>
#include <cmath>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

// The field's band loops are built twice, for AVX2 and for plain x86-64, and the one to
// run is picked when the program starts (GCC's and Clang's target_clones; water_field.cpp
// and water_shading.cpp).
// Not under ThreadSanitizer: target_clones' resolvers (ifuncs) run before TSan's runtime
// is set up, and the program crashes at start (CI's TSan build of the app tests did).
#if defined(__x86_64__) && !defined(__SANITIZE_THREAD__)
#define WATERPAINT_AVX2_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define WATERPAINT_AVX2_CLONES
#endif

namespace wp {

// One kernel, in canvas units: centre, support radius, peak value, height of the water.
struct FieldSplat {
  float x, y, radius, weight, height;
};

// The ink a splat carries, a Pigment (sim/particles.h) as floats: absorbances of red, green
// and blue per unit of the water's thickness (kThicknessPerCap), or for a stain's dot
// absorbances themselves (buildStainSplats). Beside the splats, one each, only when some
// water carries ink: clear water's frames have none and do none of the inks' work.
struct InkSplat {
  float r, g, b;
};

// Inks (docs/rendering.md, "Inks"). The renderer's unit of the water's thickness: the height
// of a usual drop's middle, heightCap / √2 (a drop of 24 particles or more at the default
// parameters: its top, flattened by the cap, is that tall), so that an ink's colour
// (model/ink.h) is what the middle of a usual drop shows over a white sheet. Heights
// are shaded in heightCaps (WaterField::surface): thickness = kThicknessPerCap · that.
inline constexpr float kThicknessPerCap = 1.41421356f;
// A compact drop's volume over its disc's area times its middle's thickness (its profile
// integrated: thickness √(2w / (1 + w)) with w ≈ 1 − (r / edge)², waterHeight): one
// particle's water is kMeanThickness · π · oneDrop² thickness units times canvas area.
inline constexpr float kMeanThickness = 0.74f;

// Where the field lies: texel = canvas · scale + offset, with the field's rows running
// bottom-up as GL's do (row 0 is the largest canvas y), so that it uploads as it is.
struct FieldMapping {
  float scale = 1;    // texels per canvas unit
  float offsetX = 0;  // texel x of canvas x = 0
  float offsetY = 0;  // texel y, counted downwards, of canvas y = 0
};

// How the water's surface is lit, for one frame: the render settings and the light worked
// out into the units WaterField::shade works in.
struct SurfaceLook {
  float shiftX = 0, shiftY = 0;          // field texels from a point to the water that shades it
  float shadow = 0.5f;                   // the shadow's darkness, 0 to 1
  float lightFlatX = 0, lightFlatY = 1;  // towards the light along the sheet, unit (y down)
  float halfway[3] = {0, 0, 1};          // unit, halfway between the light and the eye
  float tint[3] = {1, 1, 1};
  float tintStrength = 0;
  float specular = 1;
  float sheet[3] = {1, 1, 1};  // the sheet's colour: the light reflected is added as a gain of it
  float sky = 0;               // the sky the water mirrors, times a white sheet's light
};

// The mirror (docs/rendering.md, "Optics"): the share of the light water reflects seen
// straight down (Fresnel at normal incidence: water's is 2 %), and what it rises by at the
// contact line, where the surface is steepest; and how much brighter the sky the water
// mirrors is, per unit of the mirrored ray's tilt towards the light, than straight above
// (and darker away from it).
inline constexpr float kMirrorDown = 0.02f;
inline constexpr float kMirrorRim = 0.3f;
inline constexpr float kSkyTowardsLight = 0.8f;

// How the shaded texture encodes the gain of the sheet that the water pass reads
// (shaders/water.frag decodes the same): 0 to kGainKnee in steps of kSheetGainRange / 255
// (1 exactly: 85), and above, up to 6, in steps four times as coarse (kGainAboveKnee /
// 255): the sky over a dark sheet needs gains of 3 and more, and steps of 1/85 below 2 keep
// level water and the shadow's gradings smooth.
inline constexpr float kSheetGainRange = 3.0f;
inline constexpr float kGainKnee = 2.0f;
inline constexpr float kGainAboveKnee = 12.0f;
inline float encodeGain(float gain) {
  return std::min(gain, kGainKnee) * (1.0f / kSheetGainRange) +
         std::max(gain - kGainKnee, 0.0f) * (1.0f / kGainAboveKnee);
}

// How steeply water may rise from its edge: height over distance to the edge (about 50°).
// The field alone gives a spread pool a cliff at its rim, narrower than a texel in places
// and wider in others along one straight edge, and the rim's shading, sampled texel by
// texel, came out dashed; limited to this slope, every rim rises over the same distance
// for the same height, so a pool's rim is a thin even band, a small drop's a dome's.
inline constexpr float kContactSlope = 1.2f;
// The steepest the shaded surface gets: its slope smoothed over a texel either way
// (WaterField::surface) rises to about this at the contact line; the rim's shading is
// graded up to it.
inline constexpr float kRimSlope = 0.8f;

// Spread water (a pool, a line) as the surface shows it: its splats' height in caps, above
// any drop's (1 at most), which tells the two apart where the field is summed, and the share
// of the cap its top lowers to. A puddle is a film thinner than a drop, level over the dips
// between its particles; as tall as a drop, every dip between them glinted.
inline constexpr float kSpreadHeight = 8.0f;
inline constexpr float kPoolTop = 0.4f;
// How much of the water at a texel is spread water, 0 to 1, from the splats' mean height
// there in caps (field x height over field, over the cap).
inline float poolShare(float meanCaps) {
  return std::clamp((meanCaps - 1.0f) * (1.0f / (kSpreadHeight - 1.0f)), 0.0f, 1.0f);
}
// Ink in spread water is as deep as it was when pools were drawn as tall as a drop's middle,
// 1/√2 of the cap (model/ink.h's unit): the thickness the ink is seen through is the film's
// times this where the water is spread. A pool's film is kPoolTop · 8/√65 caps thick.
inline constexpr float kPoolInkDepth = 0.70710678f / (kPoolTop * 0.99227788f) - 1.0f;

// The contact shadow's darkness at its deepest, a share of RenderSettings::shadow: faint,
// as a shadow under clear water is.
inline constexpr float kShadowDepth = 0.3f;

// What a block of 4x4 field texels needs shaded (WaterField::shade): nothing, the shadow
// alone (no water can reach it), or the water and its shadow; the renderer marks its 8x8
// tiles of pixels (one block each) with the same. In order of what each covers, so that
// the larger of two (std::max) is what shading both asks for.
enum class BlockShade : std::uint8_t { None, ShadowOnly, Water };

class WaterField {
 public:
  // Starts the helper thread that builds half of the field.
  WaterField();
  ~WaterField();
  WaterField(const WaterField&) = delete;
  WaterField& operator=(const WaterField&) = delete;

  // The field's threshold: where the field passes it, there is water.
  static constexpr float kThreshold = 0.1f;

  // Sizes the field (texels; both multiples of 4, for the blocks).
  void resize(int width, int height);
  int width() const { return width_; }
  int height() const { return height_; }

  // Builds the field from the splats (in any order: the sum does not depend on it).
  // heightCap: the height that large drops flatten to (canvas units). With `inks` (one per
  // splat: FrameWater::inks), also the pigment field Σ ink_i · K_i, which shade() turns
  // into the water's colour; without (clear water), none of that work is done.
  void build(const std::vector<FieldSplat>& splats, const FieldMapping& map, float heightCap,
             const std::vector<InkSplat>* inks = nullptr);
  // Whether the last build had inks.
  bool inked() const { return inked_; }

  // Per texel, row by row from the bottom, four bytes (RGBA8 as GL reads them): the
  // signed height of the surface, 0.5 + 0.5 h / heightCap: zero height at the water's
  // edge, the height inside, the field's shortfall outside (down to −heightCap where
  // there is no water); 0 (unused); the slope of the surface (dh/dx, dh/dy, canvas
  // axes, y down), 128 + 63.5 · slope (a level surface is 128 exactly; slopes to ±2).
  const std::vector<std::uint8_t>& surface() const { return surface_; }
  // Per 4x4 block of texels (a quarter of the field's resolution each way): whether the
  // water's edge (its antialiased border included), or the field's tail just outside it
  // that the contact shadow is made of, may show in a pixel that reads this block's
  // texels.
  const std::vector<std::uint8_t>& wetBlocks() const { return wetBlocks_; }

  // Shades the surface built last (build) into shaded(), on both threads, block by block
  // as `blocks` says (one per 4x4 block of texels, row by row from the bottom). The water
  // pass (shaders/water.frag) reads it: what a pixel shows is the sheet, seen through the
  // water at a place bent by the surface's slope, times the gain.
  void shade(const SurfaceLook& look, const std::vector<BlockShade>& blocks);
  // Per texel as surface(), four bytes: red the signed height as surface()'s (0 where only
  // the shadow was shaded); green, blue, alpha the gain of the sheet seen there, over
  // kSheetGainRange: inside the water (red over 0.5) what the lens, the rim, the
  // reflection's share and the tint leave of it, plus the light the surface reflects (the
  // sky, the highlight) over the sheet's colour; outside the light the contact shadow
  // leaves (grey). Blocks not shaded hold red 0 and the sheet's full light. After a build
  // with inks, the light through the water (not what its surface reflects) is times the
  // transmittance exp(−A · thickness) per channel, A the pigment field over the field.
  const std::vector<std::uint8_t>& shaded() const { return shaded_; }

  // The field itself and field x height, per texel as surface() (for tests).
  const std::vector<float>& field() const { return field_; }
  // The pigment field, red, green, blue (after a build with inks; for tests).
  const std::vector<float>& inkField(int channel) const { return ink_[channel]; }
  const std::vector<float>& fieldHeight() const { return fieldHeight_; }
  // Builds with the plain scalar loops instead of the vectorized ones: the reference the
  // fast ones are tested against (bit for bit).
  void useReferenceKernels(bool on) { referenceKernels_ = on; }

 private:
  int width_ = 0, height_ = 0;
  // Per texel: the field and field x height.
  std::vector<float> field_, fieldHeight_;
  // Per texel, the pigment field Σ ink_i · K_i of red, green and blue: allocated and kept
  // only while the water carries ink; nonzero only within the rows' spans when inkLast_.
  std::vector<float> ink_[3];
  bool inked_ = false, inkLast_ = false;
  float heightCap_ = 1;       // the last build's
  std::vector<float> plain_;  // the signed height
  std::vector<std::uint8_t> surface_;
  std::vector<std::uint8_t> shaded_;
  // Per band, a row's scratch for shadeBand.
  struct ShadeRow {
    std::vector<float> shade, nx, ny, nz, thick;
    std::vector<float> through[3];  // with inks: the transmittance, per channel
  };
  ShadeRow shadeRows_[2];
  // Per row, the texels of plain_ and of surface_ written last time: [first, second).
  std::vector<std::pair<int, int>> written_, surfaceWritten_;
  std::vector<std::uint8_t> wetBlocks_;
  // Per row of texels, per block: whether a texel of the row in the block's columns or
  // the one either side holds the field's tail or more (blocksBand); and per band, the
  // row's texels that do, one byte each, with a zero before and after.
  std::vector<std::uint8_t> nearRows_;
  std::vector<std::uint8_t> nearTexels_[2];
  // Per row, the texels that splats reached: [begin, end), what needs clearing next time.
  std::vector<int> spanBegin_, spanEnd_;

  // The splats sorted by strips of rows (sortIntoStrips), and the sort's scratch.
  static constexpr int kStripRows = 8;
  std::vector<FieldSplat> sorted_;
  std::vector<InkSplat> sortedInks_;  // their inks, when inked
  std::vector<std::uint32_t> stripStart_, stripNext_;

  // The field is built in two bands of rows at once, each phase on both before the next.
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  const std::function<void(int)>* job_ = nullptr;  // the helper's band is 1
  bool quit_ = false;
  std::thread helper_;  // last: it starts once all the above exist
  void helperLoop();
  void onBothBands(const std::function<void(int)>& phase);

  bool referenceKernels_ = false;
  template <typename Row>
  void splat(const FieldSplat& s, const FieldMapping& map, int rowFrom, int rowTo, Row&& row);
  void sortIntoStrips(const std::vector<FieldSplat>& splats, const std::vector<InkSplat>* inks,
                      const FieldMapping& map);
  WATERPAINT_AVX2_CLONES void splatBand(const FieldMapping& map, int from, int to);
  WATERPAINT_AVX2_CLONES void heightsBand(const FieldMapping& map, float heightCap, int from,
                                          int to, std::vector<std::uint8_t>& nearTexels);
  // Per band, a row's scratch for surfaceBand: the height blurred down the rows, and its
  // difference down them.
  struct SurfaceRow {
    std::vector<float> blurred, across;
  };
  SurfaceRow surfaceRows_[2];
  WATERPAINT_AVX2_CLONES void surfaceBand(const FieldMapping& map, float heightCap, int from,
                                          int to, SurfaceRow& scratch);
  WATERPAINT_AVX2_CLONES void blocksBand(int fromBlock, int toBlock);
  WATERPAINT_AVX2_CLONES void shadeBand(const SurfaceLook& look,
                                        const std::vector<BlockShade>& blocks, int from, int to,
                                        ShadeRow& scratch);
};

// Where one kernel (1 − r²/R²)³ of peak 1 passes the threshold T (the water's edge):
// at r = R·√(1 − ∛T), so a drop's support radius is its visible radius / kEdgeAt. A low
// threshold keeps the kernel's support (what each splat fills) not much larger than the
// water it shows.
inline const float kEdgeAt = std::sqrt(1.0f - std::cbrt(WaterField::kThreshold));

// The lengths that size the water's splats, canvas units: from the method's parameters
// (Params) and the render settings (RenderSettings::dropSize).
struct SplatSizes {
  float particleRadius = 2;        // rp
  float secondActionDistance = 6;  // d2
  float oneDrop = 2.3f;            // visible radius of one particle's water: dropSize · rp
  // The smallest visible radius a drop is drawn with: kSmallestDropPixels of the view, so
  // that a drop seen small still covers the pixels its dark far edge and glint need (0: none).
  float smallestDrop = 0;
  // The height large drops flatten to.
  float heightCap() const { return 2.2f * oneDrop; }
  // A spread particle's support radius (buildSplats), and a stain's dot's.
  float particleSupport() const;
  // One particle's water: thickness units (kThicknessPerCap) times canvas area.
  float particleVolume() const { return kMeanThickness * 3.14159265f * oneDrop * oneDrop; }
};

// One body of water (a region) as the renderer sees it this frame.
struct Body {
  double n = 0, sx = 0, sy = 0;  // its particle count, and the sums of their x and y
  double cx = 0, cy = 0;         // its centre: sx / n, sy / n
  float reach = 0;               // the largest squared distance of a particle from the centre
  float spread = 0;              // 0: drawn as one drop, 1: particle by particle
  RegionId region = 0;           // its ID in the painting (the debug view's colour)
};

// What the CPU makes of the water for one frame, kept between frames so that nothing is
// reallocated: the positions drawn, the bodies and the splats.
struct FrameWater {
  std::vector<float> x, y;             // each particle's position this frame (framePositions)
  std::vector<std::uint32_t> bodyOf;   // each particle's body (buildBodies)
  std::vector<Body> bodies;            // numbered in order of their first particle
  std::vector<FieldSplat> splats;      // buildSplats
  std::vector<std::uint32_t> scratch;  // canonicalLabels'
  // Inks (buildSplatInks): one per splat, and per body the sum of its particles' pigments;
  // empty when no particle carries ink.
  std::vector<InkSplat> inks;
  std::vector<InkSplat> bodyInks;
};

// Stage 1: the positions drawn, interpolated by index between the last two steps by
// `blend` (0: previous, 1: current, clamped) when both hold as many particles and blend
// is under 1; otherwise current's.
void framePositions(const Particles& previous, const Particles& current, float blend,
                    FrameWater& water);

// Stage 2: the bodies of water, one per region of `region` (current's), numbered by
// canonicalLabels (in order of first particle, so that the picture never depends on
// hashing): count, centre, reach and spread of each. A body whose particles all lie
// within d2 of each other (a compact drop, which S8 contracts to about L2 across) gets
// spread 0 and is drawn as one drop whose area grows with its count; any other (a pool
// just painted, a line of water) spread 1, drawn particle by particle so that its outline
// follows its particles. All lie within d2 of each other when none is farther than d2/2
// from their centre; between kCompactReach and kSpreadReach (the farthest particle's
// distance from the centre, in d2) the two pictures fade across, so that a drop forming
// does not jump. A lone particle is a drop of one. Needs framePositions first.
inline constexpr float kCompactReach = 0.5f;
inline constexpr float kSpreadReach = 0.7f;
void buildBodies(const std::vector<RegionId>& region, const SplatSizes& sizes, FrameWater& water);

// A drop seen small is drawn at least this many pixels in radius (SplatSizes::smallestDrop):
// 1.6, three pixels across and a bit, the field's texels (two pixels) resolve its rim, and
// the water pass gives it a dark far edge and a lit near one. Smaller, it fell between the
// field's texel centres and showed as a pale speck or not at all.
inline constexpr float kSmallestDropPixels = 2.0f;

// Stage 3: the splats, into water.splats: first one per body that is not wholly spread,
// in body order (a drop: radius oneDrop·√count, so that its area grows with its water;
// weight 1 − spread), then one per particle of a body with some spread, in particle order
// (weight spread), reaching the larger of kParticleSupportD2·d2, which leaves no hole
// between particles d2 apart (a square lattice at d2: four kernels at d2/√2 sum to 0.22,
// over the threshold of 0.1), and kParticleSupportRp·rp, which puts a lone particle's edge
// at about 2 rp, a line's a particle radius or two beyond its outer particles. Needs
// buildBodies first.
inline constexpr float kParticleSupportD2 = 0.9f;
inline constexpr float kParticleSupportRp = 2.5f;
void buildSplats(const SplatSizes& sizes, FrameWater& water);

// Stage 4, only when some particle carries ink (anyPigment): each splat's ink into
// water.inks, one per splat in the same order: a drop's the mean of its particles'
// pigments, a spread particle's its own. The field then holds, beside Σ K_i, the pigment
// field Σ ink_i · K_i, whose ratio to it is the local ink. Needs buildSplats first; clears
// water.inks when `inked` is false.
void buildSplatInks(const std::vector<Pigment>& pigment, bool inked, FrameWater& water);

// How far a stain's dot spreads, in particle supports: a dot is one particle's water dried
// as a film where the drop's edge passed, and at 1 the dots a drying drop lays (a few units
// apart, on the rims it shrinks through) showed as separate specks, not a stain.
inline constexpr float kStainSpread = 2.0f;

// The stain's dots as splats (docs/rendering.md, "Inks"): each a normalised kernel
// K = 4 / (π R²) · (1 − r² / R²)³ (its integral 1) of radius R = kStainSpread particle
// supports (at least 1.5 field texels at `texelsPerUnit`, so that no dot falls between texel
// centres), its weight one particle's water (particleVolume) times K's peak, its ink the dot's
// pigment: summed, S(x) = Σ pigment · v · K(x − p), the absorbance of the ink dried there,
// about what the water held.
void buildStainSplats(const Stain& stain, const SplatSizes& sizes, float texelsPerUnit,
                      std::vector<FieldSplat>& dots, std::vector<InkSplat>& inks);

// The stain's absorbance at each texel of a width x height field (rows bottom-up, as
// WaterField's), four floats a texel: S for red, green, blue, and Σ K (unused). The sums
// the GPU backend's splats make by blending (splat.frag's INK variant), texel for texel.
void buildStainField(const std::vector<FieldSplat>& dots, const std::vector<InkSplat>& inks,
                     const FieldMapping& map, int width, int height, std::vector<float>& rgba);

}  // namespace wp
