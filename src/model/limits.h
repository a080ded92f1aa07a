// The limits of a painting: what a file, the command line, seeding and the app accept.
// Plain numbers that every layer above the simulation uses (the file readers refuse a
// file beyond them with a message; `new`, `seed` and the importer refuse such a canvas).
#pragma once

#include <cstddef>
#include <cstdint>

namespace wp {

// Particles in one painting. Bounds the memory a file can make us allocate before the
// water is even stepped: 20 bytes a particle for the water itself, the fast stepper's
// buffers and the renderer's per-particle arrays several times that (about 1 GiB in all
// at this count). Particle and region indices are 32 bits (RegionId, the steppers' nodes),
// far above it.
inline constexpr std::size_t kMaxParticles = 10'000'000;

// A canvas side, in canvas units (a PNG export at scale 1 is as many pixels). Bounds the
// memory of a picture of the whole canvas (16384² RGBA: 1 GiB), and is the largest
// texture side that GL 3.3 drivers commonly give (Mesa's llvmpipe among them).
inline constexpr int kMaxCanvasSide = 16384;

// |x| and |y|, in canvas units, of everything placed on the canvas that a file holds:
// particles, brush samples and their radius, the underlay's and the view's position.
// Far beyond any canvas (kMaxCanvasSide), it refuses nonsense such as 1e300, whose
// differences and squares would overflow; and it keeps what a file holds well inside the
// fast stepper's guard (kMaxFastPathCoordinate, sim/stepper.h), which is a different
// thing: above that guard the fast stepper hands the step to the reference, so that its
// grid arithmetic never meets huge numbers. The guard is a thousand times wider, so water
// read from a file, and where a step can move it, always takes the fast path (the file
// reader asserts it: io/painting_file.cpp).
inline constexpr double kMaxCanvasCoordinate = 1e9;

// A channel of a particle's pigment (absorbance per unit thickness; black ink is about 5.5):
// far beyond any ink, small enough that sums over a painting's particles stay finite.
inline constexpr double kMaxPigment = 1e6;
// A stain's dot: what a drying particle lays is its own pigment and at most half of its
// neighbours' mean (sim/ink.cpp), so at most 1.5 kMaxPigment: a stain saved always reopens.
inline constexpr double kMaxStainPigment = 2 * kMaxPigment;

// Pictures (seeded, imported, or under the water), checked from the header before a pixel
// is decoded (io/picture.h): a side, the pixels (100 megapixels: 400 MB as RGBA), and the
// file's bytes.
inline constexpr int kMaxImageSide = 16384;
inline constexpr std::int64_t kMaxImagePixels = 100'000'000;
inline constexpr std::size_t kMaxImageFileBytes = std::size_t{256} << 20;  // 256 MiB

}  // namespace wp
