// Golden renders: the project's own paintings rendered at fixed sizes, their RGBA bytes
// hashed and compared with tests/golden/hashes.txt (tests/golden/golden.h). The other
// render tests check what a picture shows and that one process renders it the same twice;
// these fail when any pixel changes at all. A change that is meant: scripts/update-golden.
//
// Each painting is drawn by both backends (the CPU's shading and the GPU's shaders, both
// of which run on llvmpipe), each with hashes of its own ("render.cpu.NAME",
// "render.gpu.NAME"), and the two pictures must agree: within 3 levels on at least 99 % of
// the pixels (docs/rendering.md says where they differ and why).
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

#include <cmath>
#include <cstdlib>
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

// The share of pixels on which two pictures of one size differ by more than `levels` in
// any channel.
double shareApart(const Image& a, const Image& b, int levels) {
  std::size_t apart = 0;
  for (std::size_t i = 0; i < a.rgba.size(); i += 4)
    for (std::size_t c = 0; c < 3; ++c)
      if (std::abs(int(a.rgba[i + c]) - int(b.rgba[i + c])) > levels) {
        ++apart;
        break;
      }
  return static_cast<double>(apart) / static_cast<double>(a.rgba.size() / 4);
}

class GoldenRender : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string error;
    ASSERT_TRUE(context_.create(error)) << error;
    for (Shading s : {Shading::Cpu, Shading::Gpu}) {  // in the context
      auto& r = renderers_[static_cast<int>(s)];
      r.emplace(loadShaderSources(), s == Shading::Gpu ? ShadingChoice::Gpu : ShadingChoice::Cpu);
      ASSERT_EQ(r->path(), RenderPath::Water) << r->shaderLog();
      ASSERT_EQ(r->shading(), s) << r->shaderLog();
    }
  }

  // `name` ("render.X") with the backend's name after "render.".
  static std::string named(const std::string& name, Shading s) {
    return "render." + std::string(shadingName(s)) + name.substr(name.find('.'));
  }

  // Both backends' pictures of the same frame: golden each, and within 3 levels of each
  // other on 99 % of the pixels.
  void expectBoth(const std::string& name, const Image (&images)[2]) {
    for (Shading s : {Shading::Cpu, Shading::Gpu})
      golden::expectHash(named(name, s), hashImage(images[static_cast<int>(s)]));
    const double apart = shareApart(images[0], images[1], 3);
    EXPECT_LE(apart, 0.01) << name << ": the backends differ by more than 3 levels on "
                           << 100 * apart << " % of the pixels";
    RecordProperty(name + ".backends_apart_percent", std::to_string(100 * apart));
  }

  // The whole canvas fitted into width x height, as `waterpaint-cli render` draws it.
  void expectRender(const std::string& name, const Document& doc, int width, int height) {
    SCOPED_TRACE(name + ", drawn by " + context_.description());  // Mesa's version matters
    Image images[2];
    for (int b = 0; b < 2; ++b) {
      std::string error;
      ASSERT_TRUE(renderToImage(*renderers_[b], doc, width, height, images[b], error)) << error;
      ASSERT_EQ(images[b].rgba.size(), static_cast<std::size_t>(width) * height * 4);
    }
    expectBoth(name, images);
  }

  OffscreenGl context_;
  std::optional<WaterRenderer> renderers_[2];  // by Shading; gone before the context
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

// Inks (docs/rendering.md, "Inks"): the sample's water in three inks and clear water, by
// region; a stain (a dried ring, denser than its middle, and a line of dots) alone on the
// sheet; and the two together, the stain seen through the water.
TEST_F(GoldenRender, InkedAndStainedPaintingsRenderAsBefore) {
  const Pigment inks[] = {Pigment(2.08, 0.98, 0.28), Pigment(0.06, 0.2, 2.08),
                          Pigment(0.22, 1.6, 1.2), Pigment::Zero()};
  Document inked = load(kAssets + "/render-sample.json");
  Particles& water = inked.painting.water;
  for (std::size_t i = 0; i < water.size(); ++i) water.pigment[i] = inks[water.region[i] % 4];
  expectRender("render.render-sample.inked", inked, 400, 250);
  Stain stain;
  for (int k = 0; k < 240; ++k) {
    const double a = 2 * kPi * k / 240;
    stain.add(Vec2(200 + 60 * std::cos(a), 125 + 60 * std::sin(a)), inks[k % 3]);
    if (k % 4 == 0)
      stain.add(Vec2(200 + 0.8 * ((k * 37) % 100 - 50), 125 + 0.8 * ((k * 53) % 100 - 50)),
                inks[k % 3]);
  }
  for (int k = 0; k < 120; ++k) stain.add(Vec2(20 + 3 * k, 230), inks[(k / 40) % 3] * 0.5);
  Document stained = load(kAssets + "/render-sample.json");
  stained.painting.water.clear();
  stained.painting.water.stain = stain;
  expectRender("render.render-sample.stained", stained, 400, 250);
  inked.painting.water.stain = stain;
  expectRender("render.render-sample.inked-over-stain", inked, 400, 250);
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
  Image images[2];
  for (int b = 0; b < 2; ++b) {
    target.bind();
    renderers_[b]->draw(before, doc.painting.water, 0.5f, view, kW, kH);
    target.read(images[b]);
  }
  SCOPED_TRACE(context_.description());
  expectBoth("render.render-sample.halfway", images);
}

}  // namespace
}  // namespace wp
