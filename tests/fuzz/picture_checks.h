// What the picture fuzz target (fuzz_pictures.cpp) checks, in one place: the target runs
// it on every input the fuzzer makes, and test_fuzz_regressions.cpp on the stored ones
// (tests/fuzz/pictures/ and tests/fuzz/regressions/pictures/) in every build.
//
// An input is kOptionBytes of seeding options (readPictureCase), then a picture file's
// bytes. The picture goes through the one picture reader (decodePicture, as stored and
// converted), decodeGreyImage and, when it decodes, validate, seedFromImage and seedWater.
// Beyond "no crash", each step's promises are checked; checkPictureInput returns the first
// one broken, in words, or "" when all hold.
#pragma once

#include "io/picture.h"
#include "model/limits.h"
#include "model/picture_placement.h"
#include "seed/grey_image.h"
#include "seed/seed.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace wp::fuzz {

// The option bytes at the start of every input (a shorter input reads as zeros past its end):
//   0  spacing: (b + 1) / 8 canvas units, 0.125 to 32
//   1  threshold: 255 Otsu (-1), else the grey level b (0 to 254)
//   2  flags: bit 0 edges (else outline); bits 1-2 polarity (0 and 3 auto, 1 dark on light,
//      2 light on dark); bits 3-4 fill (0 and 3 auto, 1 outline, 2 skeleton); bit 5 placed
//      at a scale and offset (else fitted); bits 6-7 the channels decodePicture is asked
//      for besides those stored: 1 + (b >> 6)
//   3  edge strength: b + 1 grey levels (256, beyond the limit of 255, must be refused)
//   4  canvas width: (b + 1) * 64, 64 to 16384
//   5  canvas height: the same
//   6  scale when placed: (b + 1) / 32, 1/32 to 8 canvas units a pixel
//   7  left when placed: (b - 128) * 16 canvas units
//   8  top: the same
//   9  shortest line: 255 automatic, else b / 4 canvas units
inline constexpr std::size_t kOptionBytes = 10;

// Every input goes through the reader's checks (readPictureSize, the limits among them:
// those must stop the bombs, from a few bytes). Only pictures of up to kMaxDecodedPixels are
// then decoded, and up to kMaxSeededPixels seeded: under the sanitizers decoding takes about
// 40 ms a megapixel (a 59-byte GIF that declares 97 megapixels, within the limits, took 4 s,
// three times over the 10 s a run may take), and seeding is linear in the pixels too (a
// 256x256 picture seeds in milliseconds). How long a picture at the limits takes, decoded
// and seeded: docs/seeding.md, "Limits".
inline constexpr std::int64_t kMaxDecodedPixels = std::int64_t{1} << 22;
inline constexpr std::int64_t kMaxSeededPixels = 256 * 256;

struct PictureCase {
  SeedOptions options;
  int channels = 1;          // besides 0 (as stored), which decodeGreyImage asks for
  std::string_view picture;  // the picture file's bytes
};

inline PictureCase readPictureCase(std::string_view input) {
  auto byte = [&](std::size_t i) -> unsigned {
    return i < input.size() ? static_cast<unsigned char>(input[i]) : 0u;
  };
  PictureCase c;
  SeedOptions& o = c.options;
  o.spacing = (byte(0) + 1) / 8.0;
  o.threshold = byte(1) == 255 ? -1 : static_cast<int>(byte(1));
  const unsigned flags = byte(2);
  o.mode = (flags & 1) ? SeedMode::Edges : SeedMode::Outline;
  const unsigned polarity = (flags >> 1) & 3;
  o.polarity = polarity == 1   ? LinePolarity::DarkOnLight
               : polarity == 2 ? LinePolarity::LightOnDark
                               : LinePolarity::Auto;
  const unsigned fill = (flags >> 3) & 3;
  o.fill = fill == 1 ? SeedFill::Outline : fill == 2 ? SeedFill::Skeleton : SeedFill::Auto;
  o.placement.fit = (flags & 32) == 0;
  c.channels = 1 + static_cast<int>(flags >> 6);
  o.edgeStrength = byte(3) + 1.0;
  o.canvas.width = static_cast<int>(byte(4) + 1) * 64;
  o.canvas.height = static_cast<int>(byte(5) + 1) * 64;
  o.placement.scale = (byte(6) + 1) / 32.0;
  o.placement.offset =
      Vec2((static_cast<double>(byte(7)) - 128) * 16, (static_cast<double>(byte(8)) - 128) * 16);
  o.minLineLength = byte(9) == 255 ? -1.0 : byte(9) / 4.0;
  c.picture = input.size() > kOptionBytes ? input.substr(kOptionBytes) : std::string_view();
  return c;
}

// A refusal's message: one sentence, said on one line.
inline std::string checkRefusal(const char* step, const std::string& error) {
  if (error.empty()) return std::string(step) + " refused without saying why";
  if (error.find('\n') != std::string::npos)
    return std::string(step) + " refused in more than one line: " + error;
  return "";
}

// No two particles closer than half the spacing, but neighbours along a line (seed.h).
inline std::string checkMinimumDistance(const SeedResult& r, double spacing) {
  const double least = 0.5 * spacing * (1 - 1e-9);
  struct At {
    std::size_t line, index;
  };
  // A grid of cells half a spacing wide: a closer pair lies in neighbouring cells.
  const double cell = 0.5 * spacing;
  auto key = [&](const Vec2& p, int dx, int dy) {
    const auto x = static_cast<std::int64_t>(std::floor(p.x() / cell)) + dx;
    const auto y = static_cast<std::int64_t>(std::floor(p.y() / cell)) + dy;
    return static_cast<std::uint64_t>(x) * 0x9E3779B97F4A7C15ull ^ static_cast<std::uint64_t>(y);
  };
  std::unordered_multimap<std::uint64_t, At> grid;
  for (std::size_t l = 0; l < r.lines.size(); ++l) {
    const SeedLine& line = r.lines[l];
    const std::size_t n = line.particles.size();
    for (std::size_t k = 0; k < n; ++k) {
      const Vec2& p = line.particles[k];
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const auto [from, to] = grid.equal_range(key(p, dx, dy));
          for (auto it = from; it != to; ++it) {
            const At& a = it->second;
            const bool neighbour =
                a.line == l && (a.index + 1 == k || (line.closed && a.index == 0 && k + 1 == n));
            const Vec2& q = r.lines[a.line].particles[a.index];
            if (!neighbour && (p - q).norm() < least)
              return "particles " + std::to_string(a.index) + " of line " + std::to_string(a.line) +
                     " and " + std::to_string(k) + " of line " + std::to_string(l) +
                     " are closer than half the spacing";
          }
        }
      grid.emplace(key(p, 0, 0), At{l, k});
    }
  }
  return "";
}

// A seed that succeeded: its particles and how they are placed.
inline std::string checkSeed(const GreyImage& image, const SeedOptions& o, const SeedResult& r) {
  const std::size_t count = r.particleCount();
  if (count == 0) return "seeding succeeded without a particle";
  if (count > kMaxParticles) return "seeding made more than kMaxParticles particles";
  if (o.placement.fit) {
    const PicturePlacement fitted = fitPicture(o.canvas, image.width, image.height);
    if (r.scale != fitted.scale || r.offset != fitted.offset)
      return "a fitted seed is not placed where fitPicture puts the picture";
  } else if (r.scale != o.placement.scale || r.offset != o.placement.offset) {
    return "a placed seed is not at the scale and offset asked for";
  }
  // Every particle lies on the picture (as placed), and a fitted picture lies inside the canvas.
  const double slack = 1e-9 * (1 + std::abs(r.offset.x()) + std::abs(r.offset.y()) +
                               r.scale * (image.width + image.height));
  const Vec2 lo = r.offset, hi = r.offset + r.scale * Vec2(image.width, image.height);
  for (const SeedLine& line : r.lines) {
    if (line.particles.empty()) return "a seeded line has no particles";
    for (const Vec2& p : line.particles) {
      if (!std::isfinite(p.x()) || !std::isfinite(p.y())) return "a particle is not finite";
      if (p.x() < lo.x() - slack || p.y() < lo.y() - slack || p.x() > hi.x() + slack ||
          p.y() > hi.y() + slack)
        return "a particle lies outside the picture";
      if (o.placement.fit && (p.x() < -slack || p.y() < -slack || p.x() > o.canvas.width + slack ||
                              p.y() > o.canvas.height + slack))
        return "a particle of a fitted picture lies outside the canvas";
    }
  }
  if (std::string why = checkMinimumDistance(r, o.spacing); !why.empty()) return why;
  // The water: the particles in order, each in a region of its own.
  const Particles water = seedWater(r);
  if (water.size() != count) return "seedWater's size differs from particleCount";
  std::size_t i = 0;
  for (const SeedLine& line : r.lines)
    for (const Vec2& p : line.particles) {
      if (water.position[i] != p || water.region[i] != i) return "seedWater changed a particle";
      ++i;
    }
  return "";
}

// Decoded as asked: the size within the limits, the channels asked for, every byte there.
inline std::string checkPicture(const Picture& p, int asked) {
  if (p.width < 1 || p.height < 1 || p.width > kMaxImageSide || p.height > kMaxImageSide ||
      std::int64_t{p.width} * p.height > kMaxImagePixels)
    return "a decoded picture's size is beyond the limits";
  if (asked != 0 ? p.channels != asked : p.channels < 1 || p.channels > 4)
    return "a decoded picture has other channels than asked for";
  if (p.pixels.size() != static_cast<std::size_t>(p.width) * static_cast<std::size_t>(p.height) *
                             static_cast<std::size_t>(p.channels))
    return "a decoded picture has too few or too many bytes";
  return "";
}

// The whole pipeline on one input; "" when every promise holds.
inline std::string checkPictureInput(std::string_view input) {
  const PictureCase c = readPictureCase(input);
  // The reader's checks before decoding: a refusal there is decodePicture's refusal too.
  int width = -1, height = -1;
  std::string headerError;
  const bool fits = readPictureSize(c.picture, width, height, headerError);
  if (!fits) {
    if (width != -1 || height != -1) return "a refused picture's size was set";
    if (std::string why = checkRefusal("readPictureSize", headerError); !why.empty()) return why;
  } else if (width < 1 || height < 1 || width > kMaxImageSide || height > kMaxImageSide ||
             std::int64_t{width} * height > kMaxImagePixels) {
    return "readPictureSize passed a size beyond the limits";
  } else if (std::int64_t{width} * height > kMaxDecodedPixels) {
    return "";
  }
  // The reader, as stored and converted: each refuses with a reason and leaves its output
  // alone, or gives the same picture whatever is asked for.
  Picture stored, converted;
  std::string storedError, convertedError;
  const bool storedOk = decodePicture(c.picture, 0, stored, storedError);
  const bool convertedOk = decodePicture(c.picture, c.channels, converted, convertedError);
  if (storedOk != convertedOk) return "the picture decodes with some channels and not others";
  if (!fits && (storedOk || storedError != headerError))
    return "decodePicture refused otherwise than readPictureSize";
  GreyImage grey;
  grey.width = -7;  // a failure must leave it as it is
  std::string error;
  const bool greyOk = decodeGreyImage(c.picture, grey, error);
  if (greyOk != storedOk) return "decodeGreyImage and decodePicture disagree";
  if (!storedOk) {
    if (!stored.pixels.empty() || !converted.pixels.empty() || grey.width != -7)
      return "a refused picture changed the output";
    if (std::string why = checkRefusal("decodePicture", storedError); !why.empty()) return why;
    if (std::string why = checkRefusal("decodePicture", convertedError); !why.empty()) return why;
    return checkRefusal("decodeGreyImage", error);
  }
  if (std::string why = checkPicture(stored, 0); !why.empty()) return why;
  if (std::string why = checkPicture(converted, c.channels); !why.empty()) return why;
  if (stored.width != width || stored.height != height || converted.width != stored.width ||
      converted.height != stored.height || grey.width != stored.width ||
      grey.height != stored.height)
    return "the picture's size depends on the channels asked for";
  if (grey.pixels.size() !=
      static_cast<std::size_t>(grey.width) * static_cast<std::size_t>(grey.height))
    return "a grey picture has too few or too many pixels";

  if (std::int64_t{grey.width} * grey.height > kMaxSeededPixels) return "";
  const std::string invalid = validate(c.options);
  SeedResult result;
  result.threshold = 1234;  // a failure must leave it as it is
  if (!seedFromImage(grey, c.options, result, error)) {
    if (result.threshold != 1234 || !result.lines.empty())
      return "a refused seed changed the output";
    if (!invalid.empty() && error != invalid)
      return "seeding refused bad options with another reason";
    return checkRefusal("seedFromImage", error);
  }
  if (!invalid.empty()) return "seeding accepted options that validate refuses: " + invalid;
  return checkSeed(grey, c.options, result);
}

}  // namespace wp::fuzz
