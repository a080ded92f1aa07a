// Golden renders: the project's own paintings rendered at fixed sizes, their RGBA bytes
// hashed and compared with tests/golden/hashes.txt (tests/golden/golden.h). The other
// render tests check what a picture shows and that one process renders it the same twice;
// these fail when any pixel changes at all. A change that is meant: scripts/update-golden.
//
// One set of hashes serves every build type: the pixels come from Mesa's llvmpipe, which is
// deterministic for one Mesa build (Debian 12's 22.3.6; any number of its threads), and
// from the renderer's CPU side (bodies, splats), which the project builds with
// -ffp-contract=off, so the release (RelWithDebInfo) and the ASan+UBSan (Debug) builds
// give the same bytes. Another Mesa version may round differently and needs the hashes
// made again; a mismatch names the GL that drew it.
#include "golden/golden.h"
#include "io/painting_file.h"
#include "render/looks.h"
#include "render/offscreen_gl.h"
#include "render/render_image.h"
#include "render/water_renderer.h"

#include <gtest/gtest.h>

#include <optional>
#include <string>

namespace wp {
namespace {

std::uint64_t hashImage(const Image& image) {
  golden::Fnv1a64 h;
  h.u64(static_cast<std::uint64_t>(image.width));
  h.u64(static_cast<std::uint64_t>(image.height));
  h.bytes(image.rgba.data(), image.rgba.size());
  return h.value();
}

Document load(const std::string& path) {
  Document doc;
  std::string error;
  EXPECT_TRUE(loadDocument(path, doc, error)) << error;
  return doc;
}

class GoldenRender : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string error;
    ASSERT_TRUE(context_.create(error)) << error;
    renderer_.emplace();  // in the context
    ASSERT_EQ(renderer_->path(), RenderPath::Water) << renderer_->shaderLog();
  }

  // The whole canvas fitted into width x height, as `waterpaint-cli render` draws it.
  void expectRender(const std::string& name, const Document& doc, int width, int height) {
    SCOPED_TRACE(name + ", drawn by " + context_.description());  // Mesa's version matters
    Image image;
    std::string error;
    ASSERT_TRUE(renderToImage(*renderer_, doc, width, height, image, error)) << error;
    ASSERT_EQ(image.rgba.size(), static_cast<std::size_t>(width) * height * 4);
    golden::expectHash(name, hashImage(image));
  }

  OffscreenGl context_;
  std::optional<WaterRenderer> renderer_;  // gone before the context
};

const std::string kAssets = WATERPAINT_ASSETS, kTests = WATERPAINT_TESTS;

TEST_F(GoldenRender, ThePaintingsInTheRepositoryRenderAsBefore) {
  const Document sample = load(kAssets + "/render-sample.json");
  expectRender("render.render-sample", sample, 400, 250);
  expectRender("render.demo", load(kAssets + "/demo.json"), 640, 400);
  // A version 1 file with its own sheet, tint and drop size.
  expectRender("render.v1-demo-step30", load(kTests + "/data/v1-demo-step30.json"), 640, 400);
}

TEST_F(GoldenRender, EveryLookRendersAsBefore) {
  for (const Look& look : kLooks) {
    Document doc = load(kAssets + "/render-sample.json");
    applyLook(look, doc.sheet, doc.render);
    expectRender(std::string("render.render-sample.look-") + look.name, doc, 400, 250);
  }
}

TEST_F(GoldenRender, TheDebugViewRendersAsBefore) {
  Document doc = load(kAssets + "/render-sample.json");
  doc.view.showParticles = true;
  doc.view.showWater = false;
  expectRender("render.render-sample.particles", doc, 400, 250);
  doc.view.showWater = true;  // the particles over the water
  expectRender("render.render-sample.particles-over-water", doc, 400, 250);
}

// Halfway between two states: the sample's water and the same moved by (6, 3).
TEST_F(GoldenRender, AFrameBetweenTwoStepsRendersAsBefore) {
  const Document doc = load(kAssets + "/render-sample.json");
  Particles before = doc.painting.water;
  for (Vec2& p : before.position) p += Vec2(6, 3);
  constexpr int kW = 400, kH = 250;
  RenderTarget target;
  std::string error;
  ASSERT_TRUE(target.create(kW, kH, error)) << error;
  const Document view = exportView(doc, kW, kH);
  target.bind();
  renderer_->draw(before, doc.painting.water, 0.5f, view, kW, kH);
  Image image;
  target.read(image);
  SCOPED_TRACE(context_.description());
  golden::expectHash("render.render-sample.halfway", hashImage(image));
}

}  // namespace
}  // namespace wp
