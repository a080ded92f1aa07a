// Golden seeds: the project's contour pictures (assets/contour-*.png) seeded with fixed
// options, the result hashed (every line's particles, bit for bit, its closure, and the
// placement, threshold and polarity used) and compared with tests/golden/hashes.txt
// (tests/golden/golden.h). Test Seed.TheSameSeedEveryTime checks that one process seeds the
// same twice; this fails when any particle moves at all. A change that is meant:
// scripts/update-golden.
#include "golden/golden.h"
#include "seed/grey_image.h"
#include "seed/seed.h"

#include <gtest/gtest.h>

#include <string>

namespace wp {
namespace {

std::uint64_t hashSeed(const SeedResult& r) {
  golden::Fnv1a64 h;
  h.u64(r.lines.size());
  for (const SeedLine& line : r.lines) {
    h.u64(line.closed);
    h.u64(line.particles.size());
    for (const Vec2& p : line.particles) {
      h.f64(p.x());
      h.f64(p.y());
    }
  }
  h.f64(r.scale);
  h.f64(r.offset.x());
  h.f64(r.offset.y());
  h.u64(static_cast<std::uint64_t>(static_cast<std::int64_t>(r.threshold)));
  h.u64(r.lightLines);
  return h.value();
}

void expectSeed(const std::string& name, const std::string& picture, const SeedOptions& options) {
  SCOPED_TRACE(name);
  GreyImage image;
  std::string error;
  ASSERT_TRUE(loadGreyImage(std::string(WATERPAINT_ASSETS) + "/" + picture, image, error)) << error;
  SeedResult result;
  ASSERT_TRUE(seedFromImage(image, options, result, error)) << error;
  ASSERT_GT(result.particleCount(), 0u);
  golden::expectHash(name, hashSeed(result));
}

// The app's and the command line's defaults: spacing 5, outlines, fitted into 1280 x 800.
TEST(GoldenSeed, EveryContourPictureSeedsAsBefore) {
  SeedOptions options;
  options.canvas = {1280, 800};
  for (const char* picture : {"circles", "fish", "flower", "house", "spiral"})
    expectSeed(std::string("seed.contour-") + picture, std::string("contour-") + picture + ".png",
               options);
}

TEST(GoldenSeed, OtherOptionsSeedAsBefore) {
  SeedOptions edges;
  edges.mode = SeedMode::Edges;
  expectSeed("seed.contour-flower.edges", "contour-flower.png", edges);

  SeedOptions skeleton;
  skeleton.fill = SeedFill::Skeleton;
  skeleton.spacing = 8;
  expectSeed("seed.contour-house.skeleton-spacing-8", "contour-house.png", skeleton);

  SeedOptions outline;  // at scale 2 from (30, 20), not fitted
  outline.fill = SeedFill::Outline;
  outline.placement.fit = false;
  outline.placement.scale = 2;
  outline.placement.offset = Vec2(30, 20);
  expectSeed("seed.contour-fish.outline-placed", "contour-fish.png", outline);
}

}  // namespace
}  // namespace wp
