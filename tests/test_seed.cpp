// Seeding on pictures with known lines: where the particles land, how far apart, how many,
// and what happens at rings and junctions.
#include "seed/seed.h"
#include "seed/skeleton.h"
#include "seed_test_util.h"
#include "sim/history.h"

#include <gtest/gtest.h>

#include <stb/stb_truetype.h>
#include <opencv2/imgproc.hpp>

#include <fstream>
#include <iterator>

#include <map>
#include <numbers>
#include <random>

namespace wp {
namespace {

using test::allParticles;
using test::closestNonNeighbours;
using test::distanceToSegment;
using test::drawn;
using test::neighbourGaps;
using test::toGrey;
using test::whiteSheet;

// The worst figures a test saw, written into the test report as properties
// (--gtest_output=xml:FILE), so that the quality can be quoted, not only passed.
class Worst {
 public:
  void see(const char* name, double value) {
    auto [it, fresh] = worst_.emplace(name, value);
    if (!fresh) it->second = std::max(it->second, value);
  }
  ~Worst() {
    for (const auto& [name, value] : worst_)
      testing::Test::RecordProperty(name, testing::PrintToString(value));
  }

 private:
  std::map<std::string, double> worst_;
};

SeedOptions optionsFor(const cv::Mat& m, double spacing) {
  SeedOptions o;
  o.spacing = spacing;
  o.canvas = {m.cols, m.rows};  // scale 1: canvas units are picture pixels
  return o;
}

SeedResult seedOrFail(const cv::Mat& m, const SeedOptions& o) {
  SeedResult r;
  std::string error;
  EXPECT_TRUE(seedFromImage(toGrey(m), o, r, error)) << error;
  return r;
}

void expectGapsNear(const SeedResult& r, double spacing, Worst* worst = nullptr) {
  for (const SeedLine& line : r.lines) {
    for (const double gap : neighbourGaps(line)) {
      EXPECT_NEAR(gap, spacing, 0.1 * spacing);
      if (worst) worst->see("gap_error_of_spacing", std::abs(gap - spacing) / spacing);
    }
  }
}

TEST(Seed, ThickStraightLineGivesOneRowOnItsCentre) {
  Worst worst;
  for (const int thickness : {1, 3, 6, 9, 14}) {
    for (const double angle : {0.0, 0.3, 0.46, 0.785, 1.2, 1.5708}) {
      cv::Mat m = whiteSheet(500, 500);
      const cv::Point a(250 - static_cast<int>(180 * std::cos(angle)),
                        250 - static_cast<int>(180 * std::sin(angle)));
      const cv::Point b(250 + static_cast<int>(180 * std::cos(angle)),
                        250 + static_cast<int>(180 * std::sin(angle)));
      cv::line(m, a, b, cv::Scalar(0), thickness, cv::LINE_8);
      const double spacing = 10;
      const SeedResult r = seedOrFail(m, optionsFor(m, spacing));
      SCOPED_TRACE(testing::Message() << "thickness " << thickness << " angle " << angle);
      ASSERT_EQ(r.lines.size(), 1u);
      EXPECT_FALSE(r.lines[0].closed);
      const Vec2 pa = drawn(a.x, a.y), pb = drawn(b.x, b.y);
      for (const Vec2& p : r.lines[0].particles) {
        EXPECT_LE(distanceToSegment(p, pa, pb), 1.0);
        worst.see("off_centre_px", distanceToSegment(p, pa, pb));
      }
      expectGapsNear(r, spacing, &worst);
      const double length = (pb - pa).norm();
      const double count = static_cast<double>(r.lines[0].particles.size());
      EXPECT_NEAR(count, length / spacing, 1.0);
      worst.see("count_error", std::abs(count - length / spacing));
    }
  }
}

// How far each pixel of `m` is from the edge of its ink (a pixel of ink next to paper),
// in pixels; looked up at a particle's pixel.
struct InkEdge {
  cv::Mat distance;
  explicit InkEdge(const cv::Mat& m) {
    cv::Mat ink = m < 128, eroded;
    cv::erode(ink, eroded, cv::Mat());
    cv::Mat edge = ink & ~eroded;
    cv::distanceTransform(~edge, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  }
  double at(const Vec2& p) const {
    return distance.at<float>(static_cast<int>(p.y()), static_cast<int>(p.x()));
  }
};

// Fonts of Debian's fonts-dejavu-core.
constexpr const char* kSans = "DejaVuSans.ttf";
constexpr const char* kSansBold = "DejaVuSans-Bold.ttf";
constexpr const char* kSerifBold = "DejaVuSerif-Bold.ttf";

// `text` drawn dark on white with a real font (`font`, a file of WATERPAINT_FONTS) at `pixels`
// per em, stb_truetype's antialiased coverage as grey levels. With `factor` > 1 the same picture
// `factor` times finer: every glyph at the same place (its origin at `factor` times the integer
// origin it has at factor 1), so that pixel (x, y) of the fine picture is the point
// ((x + 0.5) / factor, (y + 0.5) / factor) of the plain one.
cv::Mat textPicture(const std::string& text, float pixels, int factor = 1,
                    const char* fontFile = kSans) {
  const std::string path = std::string(WATERPAINT_FONTS) + fontFile;
  std::ifstream in(path, std::ios::binary);
  const std::vector<unsigned char> font((std::istreambuf_iterator<char>(in)),
                                        std::istreambuf_iterator<char>());
  cv::Mat m = whiteSheet(factor * (static_cast<int>(pixels * text.size() * 0.8f) + 20),
                         factor * (static_cast<int>(pixels * 1.6f) + 8));
  stbtt_fontinfo info;
  if (font.empty() || !stbtt_InitFont(&info, font.data(), 0)) {
    ADD_FAILURE() << "no font at " << path << " (fonts-dejavu-core)";
    return m;  // a blank picture: seeding it fails too, and nothing reads the font
  }
  const float scale = stbtt_ScaleForPixelHeight(&info, pixels);
  const float fine = stbtt_ScaleForPixelHeight(&info, pixels * static_cast<float>(factor));
  const int baseline = static_cast<int>(pixels) + 4;
  float x = 8;
  for (const char c : text) {
    int advance = 0, bearing = 0, x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    stbtt_GetCodepointHMetrics(&info, c, &advance, &bearing);
    stbtt_GetCodepointBitmapBox(&info, c, fine, fine, &x0, &y0, &x1, &y1);
    const int w = x1 - x0, h = y1 - y0;
    if (w > 0 && h > 0) {
      std::vector<unsigned char> glyph(static_cast<std::size_t>(w * h));
      stbtt_MakeCodepointBitmap(&info, glyph.data(), w, h, w, fine, fine, c);
      for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i) {
          std::uint8_t& p =
              m.at<std::uint8_t>(factor * baseline + y0 + j, factor * static_cast<int>(x) + x0 + i);
          p = static_cast<std::uint8_t>(
              std::min<int>(p, 255 - glyph[static_cast<std::size_t>(j * w + i)]));
        }
    }
    x += static_cast<float>(advance) * scale;
  }
  return m;
}

// A picture lit unevenly: its greys scaled from `dimmed` of themselves at the left edge to all
// of them at the right (white paper from 255 x dimmed to 255).
cv::Mat litFromTheRight(cv::Mat m, double dimmed) {
  for (int y = 0; y < m.rows; ++y)
    for (int x = 0; x < m.cols; ++x) {
      const double light = dimmed + (1 - dimmed) * x / (m.cols - 1);
      m.at<std::uint8_t>(y, x) = cv::saturate_cast<std::uint8_t>(light * m.at<std::uint8_t>(y, x));
    }
  return m;
}

// Points found by position: the nearest of them to a point, exactly, within `radius`.
class NearPoints {
 public:
  NearPoints(const std::vector<Vec2>& points, double radius) : cell_(radius) {
    for (const Vec2& p : points) cells_[cellOf(p)].push_back(p);
  }
  // The distance to the nearest point, or a number over the radius when none is within it.
  double nearest(const Vec2& p) const {
    double best = 1e9;
    const auto [cx, cy] = cellOf(p);
    for (int y = cy - 1; y <= cy + 1; ++y)
      for (int x = cx - 1; x <= cx + 1; ++x)
        if (const auto it = cells_.find({x, y}); it != cells_.end())
          for (const Vec2& q : it->second) best = std::min(best, (p - q).norm());
    return best;
  }

 private:
  std::pair<int, int> cellOf(const Vec2& p) const {
    return {static_cast<int>(std::floor(p.x() / cell_)),
            static_cast<int>(std::floor(p.y() / cell_))};
  }
  double cell_;
  std::map<std::pair<int, int>, std::vector<Vec2>> cells_;
};

// The glyphs' own centre lines, from a picture of them `factor` times finer than the one
// seeded: its ink (coverage of half or more) thinned, in the seeded picture's pixels. `all`
// gets every point of them; `strokes` the points that are strokes, without what thinning adds
// and what may go: an end branch no longer than twice the ink's half width at its junction (a
// spur into a corner, as thinning leaves at square ends and outer corners), a point less than
// half the usual half width deep in the ink (the hook a thinned line makes into a corner of a
// slanted end), and a piece (connected) shorter than 1.5 spacings (the dot of an i).
void glyphCentreLines(const cv::Mat& fine, int factor, double spacing, std::vector<Vec2>& all,
                      std::vector<Vec2>& strokes) {
  seed::Mask mask(fine.cols, fine.rows);
  for (int y = 0; y < fine.rows; ++y)
    for (int x = 0; x < fine.cols; ++x) mask.at(x, y) = fine.at<std::uint8_t>(y, x) < 128;
  seed::thinToCentreLines(mask);
  cv::Mat depth, lines(fine.rows, fine.cols, CV_8U, cv::Scalar(0)), labels, stats, centroids;
  cv::distanceTransform(fine < 128, depth, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  std::vector<float> depths;
  for (int y = 0; y < fine.rows; ++y)
    for (int x = 0; x < fine.cols; ++x)
      if (mask.at(x, y)) {
        lines.at<std::uint8_t>(y, x) = 255;
        depths.push_back(depth.at<float>(y, x));
      }
  ASSERT_FALSE(depths.empty());
  std::nth_element(depths.begin(), depths.begin() + depths.size() / 2, depths.end());
  const float usual = depths[depths.size() / 2];
  cv::connectedComponentsWithStats(lines, labels, stats, centroids, 8, CV_32S);
  auto neighbours = [&](int x, int y) {
    int n = 0;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) n += (dx || dy) && mask.at(x + dx, y + dy);
    return n;
  };
  // End branches: from each end along the line to the first junction.
  cv::Mat spur(fine.rows, fine.cols, CV_8U, cv::Scalar(0));
  for (int y = 0; y < fine.rows; ++y)
    for (int x = 0; x < fine.cols; ++x) {
      if (!mask.at(x, y) || neighbours(x, y) != 1) continue;
      std::vector<cv::Point> path = {{x, y}};
      double length = 0;
      cv::Point prev(-2, -2), cur(x, y);
      bool junction = false;
      while (!junction) {
        cv::Point next(-1, -1);
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const cv::Point q(cur.x + dx, cur.y + dy);
            if ((dx || dy) && q != prev && mask.at(q.x, q.y) && next.x < 0) next = q;
          }
        if (next.x < 0) break;  // a line with two free ends
        length += std::hypot(next.x - cur.x, next.y - cur.y);
        prev = cur;
        cur = next;
        junction = neighbours(cur.x, cur.y) >= 3;
        if (!junction) path.push_back(cur);
        if (neighbours(cur.x, cur.y) == 1) break;
      }
      if (junction && length <= 2 * depth.at<float>(cur.y, cur.x))
        for (const cv::Point& q : path) spur.at<std::uint8_t>(q.y, q.x) = 1;
    }
  for (int y = 0; y < fine.rows; ++y)
    for (int x = 0; x < fine.cols; ++x) {
      if (!mask.at(x, y)) continue;
      const Vec2 p = Vec2(x + 0.5, y + 0.5) / factor;
      all.push_back(p);
      const int l = labels.at<int>(y, x);
      if (stats.at<int>(l, cv::CC_STAT_AREA) >= 1.5 * spacing * factor &&
          !spur.at<std::uint8_t>(y, x) && depth.at<float>(y, x) >= 0.5f * usual)
        strokes.push_back(p);
    }
}

// Every stroke of `text` at `pixels` an em, seeded at `spacing`, keeps particles on its centre
// line, measured on the glyphs' own centre lines (glyphCentreLines, four times finer), not the
// seeder's: no point of a stroke is farther than 1.5 spacings from a particle (no stem, arm,
// bar or descender lost), every particle is within 1.5 px of a centre line, and no two
// particles are closer than half the spacing.
// With `dimmed`, the picture seeded is lit unevenly: its greys scaled from `dimmed` of
// themselves at the left edge to all of them at the right (paper 255 x dimmed to 255).
void expectEveryStrokeKept(const std::string& text, float pixels, double spacing,
                           double dimmed = 1.0, const char* font = kSans) {
  SCOPED_TRACE(testing::Message() << '"' << text << "\" in " << font << " at " << pixels
                                  << " px an em, spacing " << spacing << ", light from " << dimmed
                                  << " to 1");
  constexpr int kFine = 4;
  const cv::Mat m = litFromTheRight(textPicture(text, pixels, 1, font), dimmed);
  const std::vector<Vec2> particles = allParticles(seedOrFail(m, optionsFor(m, spacing)));
  std::vector<Vec2> all, centre;
  glyphCentreLines(textPicture(text, pixels, kFine, font), kFine, spacing, all, centre);
  ASSERT_FALSE(centre.empty());

  const NearPoints nearParticle(particles, 1.5 * spacing), nearCentre(all, 1.5);
  int lost = 0, off = 0;
  double farthest = 0, worstOff = 0;
  for (const Vec2& p : centre) {
    const double d = nearParticle.nearest(p);
    farthest = std::max(farthest, std::min(d, 1e3));
    if (d > 1.5 * spacing && ++lost <= 8)
      ADD_FAILURE() << "no particle near the stroke at " << p.transpose();
  }
  for (const Vec2& p : particles) {
    const double d = nearCentre.nearest(p);
    worstOff = std::max(worstOff, std::min(d, 1e3));
    if (d > 1.5 && ++off <= 8) ADD_FAILURE() << "a particle off the strokes at " << p.transpose();
  }
  EXPECT_EQ(lost, 0) << "of " << centre.size() << " centre line points; farthest " << farthest;
  EXPECT_EQ(off, 0) << "of " << particles.size() << " particles; worst " << worstOff << " px";
  double closest = 1e9;  // any two, neighbours along a line included
  for (std::size_t i = 0; i < particles.size(); ++i)
    for (std::size_t j = i + 1; j < particles.size(); ++j)
      closest = std::min(closest, (particles[i] - particles[j]).norm());
  EXPECT_GE(closest, 0.5 * spacing);
  Worst worst;
  worst.see("text_farthest_from_a_particle_of_spacing", farthest / spacing);
  worst.see("text_off_centre_px", worstOff);
  worst.see("text_closest_of_spacing", -closest / spacing);
}

// Letters with stems, arms, bars and descenders in a real font: at 20 and 40 px an em
// (spacing an eighth of the em: 2.5 px at 20, letters 15 px tall), and at 15 and 16 px an em
// at 2.5 px (letters about 11 px tall, stems under two pixels: the arms of the k, the stems
// of b, d, h, the descenders of p and q).
TEST(Seed, EveryStrokeOfSmallTextKeepsItsParticles) {
  for (const float pixels : {20.0f, 40.0f}) expectEveryStrokeKept("bdhkltfpq", pixels, pixels / 8);
  for (const float pixels : {15.0f, 16.0f})
    expectEveryStrokeKept("detestable bdhkpqt flight", pixels, 2.5);
}

// A whole line of text, large, at the default spacing: no piece of any stroke lost.
TEST(Seed, ALargeLineOfTextLosesNoPieceOfAStroke) {
  const std::string line = "The quick brown fox jumps over the lazy dog 0123456789";
  expectEveryStrokeKept(line, 100, 5);  // stems 8 px wide: 1.6 spacings
  expectEveryStrokeKept(line, 64, 4);
  expectEveryStrokeKept(line, 48, 2.5);  // the points of the w, 1.6 px off when smoothed
}

// Bold faces at S 2.5, their strokes two to three spacings wide (up to 7 px at 40 px an em):
// every stroke kept, the crossbar and the foot of the t and the hook of the f included.
// DejaVu Serif Bold at 32 px is left out: the flags of its serifs and the tip of its t's tail
// are two pixels thin there, their last pixel a pixel from the paper, as a line's hook into a
// corner of its stroke's end is (see docs/seeding.md).
TEST(Seed, EveryStrokeOfBoldTextKeepsItsParticles) {
  for (const float pixels : {24.0f, 32.0f, 40.0f})
    expectEveryStrokeKept("detestable bdhkpqt flight", pixels, 2.5, 1.0, kSansBold);
  for (const float pixels : {24.0f, 40.0f})
    expectEveryStrokeKept("detestable bdhkpqt flight", pixels, 2.5, 1.0, kSerifBold);
}

// The crossbar of a bold t is two arms hardly longer than the stem is wide, as short as the
// spurs that thinning leaves at the corners of a thick stroke's end; but each goes on straight
// from the other, and both keep water.
TEST(Seed, TheCrossbarOfABoldTKeepsBothArms) {
  for (const float pixels : {32.0f, 40.0f}) {
    SCOPED_TRACE(testing::Message() << pixels << " px an em");
    const cv::Mat m = textPicture("t", pixels, 1, kSansBold);
    // The stem: the ink's columns a quarter of the way up from the picture's lowest ink; the
    // bar: the rows where the ink is widest.
    int top = m.rows, bottom = 0, barRow = 0, barWidth = 0;
    for (int y = 0; y < m.rows; ++y) {
      const int width = cv::countNonZero(m.row(y) < 128);
      if (width > 0) {
        top = std::min(top, y);
        bottom = y;
      }
      if (width > barWidth) {
        barWidth = width;
        barRow = y;
      }
    }
    const cv::Mat stemRow = m.row(bottom - (bottom - top) / 4) < 128;
    int stemLeft = m.cols, stemRight = 0;
    for (int x = 0; x < m.cols; ++x)
      if (stemRow.at<std::uint8_t>(0, x)) {
        stemLeft = std::min(stemLeft, x);
        stemRight = x;
      }
    int left = 0, right = 0;
    for (const SeedLine& line : seedOrFail(m, optionsFor(m, 2.5)).lines)
      for (const Vec2& p : line.particles) {
        if (std::abs(p.y() - (barRow + 0.5)) > 3) continue;
        left += p.x() < stemLeft;
        right += p.x() > stemRight + 1;
      }
    EXPECT_GE(left, 1);
    EXPECT_GE(right, 1);
  }
}

// A page lit unevenly, its paper from 90 at one side to 255 at the other, darker than the
// ink on the bright side in part of it: no one grey parts ink from paper, but the light is
// evened out first, and every stroke keeps its particles, none on the dark paper.
TEST(Seed, TextOnUnevenlyLitPaperKeepsItsStrokes) {
  expectEveryStrokeKept("detestable bdhkpqt flight", 20, 2.5, 90.0 / 255);
  expectEveryStrokeKept("The quick brown fox jumps over the lazy dog", 40, 4, 90.0 / 255);
}

// On unevenly lit paper the threshold is a grey of the evened picture whether it is found or
// given: the automatic one given back by hand (as the import panel's hand-set threshold
// starts) seeds the same particles.
TEST(Seed, AThresholdGivenByHandMeansWhatTheAutomaticOneMeant) {
  const cv::Mat m = litFromTheRight(textPicture("detestable bdhkpqt flight", 20), 90.0 / 255);
  SeedOptions options = optionsFor(m, 2.5);
  const SeedResult automatic = seedOrFail(m, options);
  ASSERT_GE(automatic.threshold, 0);
  EXPECT_TRUE(automatic.lightEvened) << "what the import panel and the command line say";
  options.threshold = automatic.threshold;
  const SeedResult byHand = seedOrFail(m, options);
  EXPECT_EQ(byHand.threshold, automatic.threshold);
  EXPECT_TRUE(byHand.lightEvened);
  const cv::Mat even = textPicture("detestable bdhkpqt flight", 20);
  EXPECT_FALSE(seedOrFail(even, optionsFor(even, 2.5)).lightEvened);
  ASSERT_EQ(byHand.lines.size(), automatic.lines.size());
  for (std::size_t i = 0; i < byHand.lines.size(); ++i)
    EXPECT_EQ(byHand.lines[i].particles, automatic.lines[i].particles) << "line " << i;
}

// Dots: a blot too small for a line a spacing long but a quarter of S² or more in area (the
// dot of an i) gets one particle at its centre; a speck of a pixel or two gets none.
TEST(Seed, ADotGetsOneParticleAndASpeckNone) {
  cv::Mat m = whiteSheet(200, 100);
  cv::circle(m, {50, 40}, 2, cv::Scalar(0), cv::FILLED);
  cv::circle(m, {100, 40}, 2, cv::Scalar(0), cv::FILLED);
  m.at<std::uint8_t>(40, 150) = 0;  // a speck
  cv::line(m, {20, 80}, {180, 80}, cv::Scalar(0), 3);
  const SeedResult r = seedOrFail(m, optionsFor(m, 5));
  std::vector<Vec2> dots, specks;
  for (const SeedLine& line : r.lines)
    for (const Vec2& p : line.particles)
      if (p.y() < 60) (p.x() < 125 ? dots : specks).push_back(p);
  ASSERT_EQ(dots.size(), 2u);
  EXPECT_LE((dots[0] - drawn(50, 40)).norm(), 0.5);
  EXPECT_LE((dots[1] - drawn(100, 40)).norm(), 0.5);
  EXPECT_TRUE(specks.empty());
}

// A filled disc with a white bar through it (two filled halves) seeds their outlines:
// every particle within 1.5 px of the ink's edge, none inside, and the whole edge has
// particles along it. Forced to centre lines (SeedFill::Skeleton), the inside has them.
// A logo that fills most of its picture, on white (python3-skimage's logo.png is a disc
// over 78 % of it): the white round it holds the picture's edge, so it is the ground and
// the disc's outline is seeded; not the white, whose outline would run along the picture's
// edge. A dark drawing with white lines inside it (the edge all dark) still gets them.
// A square blot 2 to 5 spacings across thins to nothing a spacing long (or to an X of
// spurs), and no line gives it water: it used to seed nothing at all ("no lines long
// enough"). Up to 3 spacings across it is one drop at its centre; wider, its outline.
TEST(Seed, ABlotIsNeverLost) {
  for (const double spacing : {2.5, 4.0, 6.0})
    for (const int side : {3, 5, 6, 7, 8, 10, 12}) {
      SCOPED_TRACE(testing::Message() << "a square of " << side << " px at S " << spacing);
      cv::Mat m = whiteSheet(60, 60);
      cv::rectangle(m, cv::Point(20, 20), cv::Point(20 + side - 1, 20 + side - 1), cv::Scalar(0),
                    cv::FILLED);
      const SeedResult r = seedOrFail(m, optionsFor(m, spacing));
      const Vec2 centre(20 + 0.5 * side, 20 + 0.5 * side);
      if (side <= 3 * spacing) {
        ASSERT_EQ(r.particleCount(), 1u);
        EXPECT_LT((r.lines[0].particles[0] - centre).norm(), 1.0);
      } else {
        const InkEdge edge(m);
        EXPECT_GE(r.particleCount(), 4u * side / static_cast<std::size_t>(2 * spacing));
        for (const SeedLine& line : r.lines)
          for (const Vec2& p : line.particles) EXPECT_LE(edge.at(p), 1.5) << p.transpose();
      }
    }
}

TEST(Seed, TheSideThatHoldsThePicturesEdgeIsTheGround) {
  cv::Mat m = whiteSheet(400, 400);
  cv::circle(m, cv::Point(200, 200), 190, cv::Scalar(60), cv::FILLED, cv::LINE_8);
  const SeedResult r = seedOrFail(m, optionsFor(m, 5));
  EXPECT_FALSE(r.lightLines);
  int onTheEdge = 0, onTheDisc = 0;
  for (const SeedLine& line : r.lines)
    for (const Vec2& p : line.particles) {
      const Vec2 q = p - drawn(200, 200);
      onTheDisc += std::abs(q.norm() - 190) <= 2;
      const Vec2 c = p - drawn(0, 0);
      onTheEdge += std::min({c.x(), c.y(), 400 - c.x(), 400 - c.y()}) < 5;
    }
  EXPECT_EQ(onTheEdge, 0);
  EXPECT_GT(onTheDisc, 0.9 * 2 * 3.14159265 * 190 / 5);
  cv::Mat dark(300, 300, CV_8U, cv::Scalar(30));
  cv::line(dark, {40, 150}, {260, 150}, cv::Scalar(230), 3);
  const SeedResult lines = seedOrFail(dark, optionsFor(dark, 5));
  EXPECT_TRUE(lines.lightLines);
}

TEST(Seed, AFilledShapeSeedsItsOutline) {
  cv::Mat m = whiteSheet(500, 500);
  cv::circle(m, cv::Point(250, 250), 150, cv::Scalar(0), cv::FILLED, cv::LINE_8);
  cv::rectangle(m, cv::Point(60, 240), cv::Point(440, 259), cv::Scalar(255), cv::FILLED);
  const InkEdge edge(m);
  const double spacing = 5;
  const SeedResult r = seedOrFail(m, optionsFor(m, spacing));
  Worst worst;
  std::size_t count = 0;
  for (const SeedLine& line : r.lines)
    for (const Vec2& p : line.particles) {
      EXPECT_LE(edge.at(p), 1.5) << p.transpose();
      worst.see("off_outline_px", edge.at(p));
      ++count;
    }
  // Along the whole edge: the edge's length over S particles, give or take a tenth.
  const double outline = 2 * (3.14159265 * 150 - 2 * std::asin(10.0 / 150) * 150) + 2 * 298;
  EXPECT_NEAR(static_cast<double>(count), outline / spacing, 0.1 * outline / spacing);
  // Every edge pixel of the ink has a particle within a spacing.
  cv::Mat ink = m < 128, eroded;
  cv::erode(ink, eroded, cv::Mat());
  int uncovered = 0;
  for (int y = 0; y < m.rows; y += 3)
    for (int x = 0; x < m.cols; x += 3) {
      if (!ink.at<std::uint8_t>(y, x) || eroded.at<std::uint8_t>(y, x)) continue;
      double nearest = 1e9;
      for (const SeedLine& line : r.lines)
        for (const Vec2& p : line.particles) nearest = std::min(nearest, (p - drawn(x, y)).norm());
      uncovered += nearest > spacing;
    }
  EXPECT_EQ(uncovered, 0);

  SeedOptions skeleton = optionsFor(m, spacing);
  skeleton.fill = SeedFill::Skeleton;
  int inside = 0;
  for (const SeedLine& line : seedOrFail(m, skeleton).lines)
    for (const Vec2& p : line.particles) inside += edge.at(p) > 10;
  EXPECT_GT(inside, 20) << "a stick figure when asked for";
}

// One drawing, two treatments: a filled square gets its outline, the thin lines that leave
// it their centre lines (one row each, on the middle of the line). Forced to outlines
// (SeedFill::Outline), a thin line gets both its sides.
TEST(Seed, AFilledShapeAndThinLinesEachGetTheirOwn) {
  cv::Mat m = whiteSheet(500, 500);
  cv::rectangle(m, cv::Point(150, 150), cv::Point(300, 300), cv::Scalar(0), cv::FILLED);
  cv::line(m, cv::Point(300, 225), cv::Point(460, 225), cv::Scalar(0), 3);
  cv::line(m, cv::Point(40, 400), cv::Point(460, 400), cv::Scalar(0), 5);
  const InkEdge edge(m);
  const double spacing = 5;
  const SeedResult r = seedOrFail(m, optionsFor(m, spacing));
  int onSquare = 0, onLines = 0;
  for (const SeedLine& line : r.lines)
    for (const Vec2& p : line.particles) {
      if (p.x() < 306 && p.y() > 140 && p.y() < 310) {  // the square, its edge
        EXPECT_LE(edge.at(p), 1.5) << p.transpose();
        ++onSquare;
      } else if (std::abs(p.y() - 225.5) < 4) {  // the 3 px line leaving it
        EXPECT_LE(std::abs(p.y() - 225.5), 1.5) << p.transpose();
        ++onLines;
      } else if (std::abs(p.y() - 400.5) < 6) {  // the 5 px line on its own
        EXPECT_LE(std::abs(p.y() - 400.5), 1.0) << p.transpose();
        ++onLines;
      }
    }
  EXPECT_NEAR(onSquare, 4 * 150 / spacing, 12);
  EXPECT_NEAR(onLines, (160 + 420) / spacing, 8);

  SeedOptions outline = optionsFor(m, spacing);
  outline.fill = SeedFill::Outline;
  int sides = 0;
  for (const SeedLine& line : seedOrFail(m, outline).lines)
    for (const Vec2& p : line.particles)
      if (p.x() > 100 && p.x() < 400 && std::abs(p.y() - 400.5) < 6) sides += 1;
  EXPECT_NEAR(sides, 2 * 300 / spacing, 12) << "both sides of the 5 px line";
}

TEST(Seed, CircleGivesAClosedRingWithoutGapOrPileUp) {
  Worst worst;
  for (const int radius : {15, 40, 100, 180}) {
    for (const int thickness : {2, 5, 11}) {
      cv::Mat m = whiteSheet(400, 400);
      cv::circle(m, cv::Point(200, 200), radius, cv::Scalar(0), thickness, cv::LINE_AA);
      const double spacing = 8;
      const SeedResult r = seedOrFail(m, optionsFor(m, spacing));
      SCOPED_TRACE(testing::Message() << "radius " << radius << " thickness " << thickness);
      ASSERT_EQ(r.lines.size(), 1u);
      EXPECT_TRUE(r.lines[0].closed);
      const Vec2 centre = drawn(200, 200);
      for (const Vec2& p : r.lines[0].particles) {
        EXPECT_NEAR((p - centre).norm(), radius, 1.0);
        worst.see("off_centre_px", std::abs((p - centre).norm() - radius));
      }
      // Every gap, the one where the ring closes included.
      expectGapsNear(r, spacing, &worst);
      const std::vector<double> gaps = neighbourGaps(r.lines[0]);
      const auto [lo, hi] = std::minmax_element(gaps.begin(), gaps.end());
      EXPECT_LT(*hi - *lo, 0.1 * spacing);
      worst.see("gap_spread_of_spacing", (*hi - *lo) / spacing);
      const double count = static_cast<double>(r.lines[0].particles.size());
      EXPECT_NEAR(count, 2 * std::numbers::pi * radius / spacing, 1.0);
      worst.see("count_error", std::abs(count - 2 * std::numbers::pi * radius / spacing));
    }
  }
}

// A segment with its centre line in seed coordinates.
struct Segment {
  cv::Point a, b;
};

double distanceToDrawing(const Vec2& p, const std::vector<Segment>& segments) {
  double best = 1e9;
  for (const Segment& s : segments)
    best = std::min(best, distanceToSegment(p, drawn(s.a.x, s.a.y), drawn(s.b.x, s.b.y)));
  return best;
}

void checkJunctions(const std::vector<Segment>& segments, int thickness, double spacing,
                    Worst& worst) {
  cv::Mat m = whiteSheet(400, 400);
  for (const Segment& s : segments) cv::line(m, s.a, s.b, cv::Scalar(0), thickness, cv::LINE_8);
  const SeedResult r = seedOrFail(m, optionsFor(m, spacing));
  ASSERT_FALSE(r.lines.empty());
  EXPECT_GE(closestNonNeighbours(r), spacing / 2);
  worst.see("closest_at_junctions_below_spacing", -closestNonNeighbours(r) / spacing);
  expectGapsNear(r, spacing, &worst);
  for (const SeedLine& line : r.lines) {
    for (const Vec2& p : line.particles) {
      EXPECT_LE(distanceToDrawing(p, segments), 1.0);
      worst.see("off_centre_px", distanceToDrawing(p, segments));
    }
  }
}

TEST(Seed, WhereLinesMeetNoTwoParticlesAreCloserThanHalfTheSpacing) {
  Worst worst;  // closest_at_junctions_below_spacing is minus the closest distance / S
  for (const int thickness : {3, 7}) {
    for (const double spacing : {6.0, 10.0, 15.0}) {
      SCOPED_TRACE(testing::Message() << "thickness " << thickness << " spacing " << spacing);
      {
        SCOPED_TRACE("cross");
        checkJunctions({{{50, 200}, {350, 200}}, {{200, 50}, {200, 350}}}, thickness, spacing,
                       worst);
      }
      {
        SCOPED_TRACE("T");
        checkJunctions({{{50, 100}, {350, 100}}, {{200, 100}, {200, 350}}}, thickness, spacing,
                       worst);
      }
      {
        SCOPED_TRACE("star of four lines");
        checkJunctions({{{50, 200}, {350, 200}},
                        {{200, 50}, {200, 350}},
                        {{80, 80}, {320, 320}},
                        {{80, 320}, {320, 80}}},
                       thickness, spacing, worst);
      }
      {
        SCOPED_TRACE("Y");
        checkJunctions({{{200, 200}, {200, 360}}, {{200, 200}, {60, 60}}, {{200, 200}, {340, 60}}},
                       thickness, spacing, worst);
      }
    }
  }
}

// Where a stroke meets another one, its water reaches the other's: every point of the drawn
// centre lines has a particle within a spacing, at T and L joins and crossings of lines up to
// 3 spacings wide, the joins included (a line's free end may stop short: half its width, and
// up to 3/4 S beyond its last particle). Lines 2.4 spacings wide, as in bold text, used to
// be taken for areas where they meet, and lost two spacings of water there.
TEST(Seed, WhereStrokesMeetTheWaterHasNoGap) {
  const std::vector<std::vector<Segment>> drawings = {
      {{{50, 100}, {350, 100}}, {{200, 100}, {200, 350}}},                              // T
      {{{50, 200}, {350, 200}}, {{200, 50}, {200, 350}}},                               // cross
      {{{60, 60}, {60, 300}}, {{60, 300}, {300, 300}}},                                 // L
      {{{100, 100}, {300, 100}}, {{300, 100}, {300, 300}}, {{300, 300}, {100, 300}}}};  // U
  Worst worst;
  for (const int thickness : {3, 5, 7, 9}) {
    for (const double spacing : {2.5, 4.0, 6.0}) {
      // cv::line draws thickness + 1 pixels wide; wider than 3 spacings, it is an area,
      // whose outline is seeded.
      if (thickness + 1 > 3 * spacing) continue;
      for (std::size_t d = 0; d < drawings.size(); ++d) {
        const std::vector<Segment>& drawing = drawings[d];
        cv::Mat m = whiteSheet(400, 400);
        for (const Segment& s : drawing)
          cv::line(m, s.a, s.b, cv::Scalar(0), thickness, cv::LINE_8);
        const NearPoints near(allParticles(seedOrFail(m, optionsFor(m, spacing))), 3 * spacing);
        const auto freeEnd = [&](const Vec2& p) {  // on one segment only: not at a join
          int on = 0;
          for (const Segment& s : drawing)
            on += distanceToSegment(p, drawn(s.a.x, s.a.y), drawn(s.b.x, s.b.y)) <= 1;
          return on == 1;
        };
        double farthest = 0;
        for (const Segment& s : drawing) {
          const Vec2 a = drawn(s.a.x, s.a.y), b = drawn(s.b.x, s.b.y);
          for (double t = 0; t <= 1; t += 0.25 / (b - a).norm()) {
            const Vec2 p = a + t * (b - a);
            const bool nearAnEnd = std::min((p - a).norm(), (p - b).norm()) < thickness;
            if (nearAnEnd && freeEnd(p)) continue;
            farthest = std::max(farthest, near.nearest(p) / spacing);
          }
        }
        EXPECT_LE(farthest, 1.0) << "thickness " << thickness << ", spacing " << spacing
                                 << ", drawing " << d;
        worst.see("join_gap_of_spacing", farthest);
      }
    }
  }
}

TEST(Seed, ACrossIsTwoStraightLines) {
  cv::Mat m = whiteSheet(400, 400);
  cv::line(m, {50, 200}, {350, 200}, cv::Scalar(0), 7);
  cv::line(m, {200, 50}, {200, 350}, cv::Scalar(0), 7);
  const SeedResult r = seedOrFail(m, optionsFor(m, 10));
  // The first stroke whole; the second cut where it crosses the first.
  ASSERT_EQ(r.lines.size(), 3u);
  EXPECT_NEAR(static_cast<double>(r.lines[0].particles.size()), 300 / 10.0, 1.0);
}

TEST(Seed, ParticlesPerLineFollowTheLength) {
  cv::Mat m = whiteSheet(600, 300);
  const int lengths[] = {40, 95, 230, 510};
  for (int i = 0; i < 4; ++i)
    cv::line(m, {40, 40 + 60 * i}, {40 + lengths[i], 40 + 60 * i}, cv::Scalar(0), 5);
  const double spacing = 9;
  const SeedResult r = seedOrFail(m, optionsFor(m, spacing));
  ASSERT_EQ(r.lines.size(), 4u);
  // Longest first.
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(static_cast<double>(r.lines[static_cast<std::size_t>(3 - i)].particles.size()),
                lengths[i] / spacing, 1.0);
  }
}

TEST(Seed, LightLinesOnDarkAreFoundByThemselvesOrWhenAskedFor) {
  cv::Mat dark(300, 300, CV_8U, cv::Scalar(30));
  cv::circle(dark, {150, 150}, 90, cv::Scalar(220), 6);
  cv::Mat light = 255 - dark;
  const SeedResult a = seedOrFail(light, optionsFor(light, 8));
  SeedOptions o = optionsFor(dark, 8);
  const SeedResult b = seedOrFail(dark, o);
  o.polarity = LinePolarity::LightOnDark;
  const SeedResult c = seedOrFail(dark, o);
  EXPECT_FALSE(a.lightLines);
  EXPECT_TRUE(b.lightLines);
  EXPECT_TRUE(c.lightLines);
  ASSERT_EQ(a.lines.size(), 1u);
  ASSERT_EQ(b.lines.size(), 1u);
  ASSERT_EQ(c.lines.size(), 1u);
  EXPECT_EQ(a.lines[0].particles, b.lines[0].particles);
  EXPECT_EQ(b.lines[0].particles, c.lines[0].particles);
  // Forced the wrong way round, the ground is the line: whatever comes out, it is not the ring.
  o.polarity = LinePolarity::DarkOnLight;
  SeedResult d;
  std::string error;
  if (seedFromImage(toGrey(dark), o, d, error)) {
    EXPECT_NE(d.particleCount(), c.particleCount());
  }
}

TEST(Seed, AGivenThresholdIsUsed) {
  cv::Mat m = whiteSheet(300, 300);
  cv::circle(m, {150, 150}, 100, cv::Scalar(100), 5);  // mid grey
  cv::circle(m, {150, 150}, 50, cv::Scalar(0), 5);     // black
  SeedOptions o = optionsFor(m, 8);
  o.threshold = 50;  // only the black ring is line
  const SeedResult r = seedOrFail(m, o);
  EXPECT_EQ(r.threshold, 50);
  ASSERT_EQ(r.lines.size(), 1u);
  EXPECT_NEAR((r.lines[0].particles[0] - drawn(150, 150)).norm(), 50, 1.0);
  o.threshold = 150;  // both
  EXPECT_EQ(seedOrFail(m, o).lines.size(), 2u);
}

TEST(Seed, EdgesOfAPhotoBecomeLines) {
  // A dark disc on a light, noisy, soft-edged ground: a photo, not a drawing.
  cv::Mat m(400, 400, CV_8U, cv::Scalar(200));
  cv::circle(m, {200, 200}, 120, cv::Scalar(60), cv::FILLED, cv::LINE_AA);
  cv::GaussianBlur(m, m, cv::Size(0, 0), 2.0);
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0, 4);
  for (auto it = m.begin<std::uint8_t>(); it != m.end<std::uint8_t>(); ++it)
    *it = cv::saturate_cast<std::uint8_t>(*it + noise(rng));
  SeedOptions o = optionsFor(m, 8);
  o.mode = SeedMode::Edges;
  const SeedResult r = seedOrFail(m, o);
  ASSERT_EQ(r.lines.size(), 1u);
  EXPECT_TRUE(r.lines[0].closed);
  for (const Vec2& p : r.lines[0].particles) EXPECT_NEAR((p - drawn(200, 200)).norm(), 120, 1.5);
  expectGapsNear(r, 8);
  // An edge far weaker than the strength asked for is no edge.
  o.edgeStrength = 250;
  SeedResult none;
  std::string error;
  EXPECT_FALSE(seedFromImage(toGrey(m), o, none, error));
}

TEST(Seed, ThePictureIsFittedIntoTheCanvasKeepingItsShape) {
  cv::Mat m = whiteSheet(200, 100);
  cv::circle(m, {100, 50}, 30, cv::Scalar(0), 4);
  SeedOptions o = optionsFor(m, 8);
  o.canvas = {800, 800};  // 4x wider, 8x taller: the width decides, scale 4, centred
  const SeedResult r = seedOrFail(m, o);
  EXPECT_EQ(r.scale, 4.0);
  EXPECT_EQ(r.offset, Vec2(0, 200));
  ASSERT_EQ(r.lines.size(), 1u);
  const Vec2 centre = r.offset + r.scale * drawn(100, 50);
  for (const Vec2& p : r.lines[0].particles) EXPECT_NEAR((p - centre).norm(), 4 * 30, 4 * 1.0);
  expectGapsNear(r, 8);

  o.placement = {false, 0.5, Vec2(10, 20)};
  const SeedResult s = seedOrFail(m, o);
  EXPECT_EQ(s.scale, 0.5);
  const Vec2 c2 = Vec2(10, 20) + 0.5 * drawn(100, 50);
  for (const Vec2& p : s.lines[0].particles) EXPECT_NEAR((p - c2).norm(), 15, 0.5);
  expectGapsNear(s, 8);
}

TEST(Seed, EveryParticleStartsInARegionOfItsOwn) {
  cv::Mat m = whiteSheet(300, 300);
  cv::circle(m, {150, 150}, 80, cv::Scalar(0), 5);
  cv::line(m, {20, 280}, {280, 280}, cv::Scalar(0), 5);
  const SeedResult r = seedOrFail(m, optionsFor(m, 8));
  Particles water;
  water.add(Vec2(1, 1), 0);
  appendWater(water, seedWater(r));
  EXPECT_EQ(water.size(), r.particleCount() + 1);
  EXPECT_EQ(countRegions(water), water.size());
  EXPECT_EQ(water.position[1], r.lines[0].particles[0]);
}

TEST(Seed, TheSameSeedEveryTime) {
  cv::Mat m = whiteSheet(300, 300);
  cv::ellipse(m, {150, 150}, {100, 60}, 20, 0, 360, cv::Scalar(0), 6);
  cv::line(m, {20, 20}, {280, 280}, cv::Scalar(0), 4);
  for (const SeedMode mode : {SeedMode::Outline, SeedMode::Edges}) {
    SeedOptions o = optionsFor(m, 7);
    o.mode = mode;
    const SeedResult a = seedOrFail(m, o), b = seedOrFail(m, o);
    ASSERT_EQ(a.lines.size(), b.lines.size());
    for (std::size_t i = 0; i < a.lines.size(); ++i)
      EXPECT_EQ(a.lines[i].particles, b.lines[i].particles);
  }
}

// A picture wider than 4096 pixels, where OpenCV 4.6's exact distance transform goes wrong
// (seed.cpp, distanceToPaper; found by fuzzing: seeding read outside its mask), seeds as a
// narrow one does: the same drawing (a strip of speckle, full of junctions and spurs),
// moved 4500 pixels to the right, gets the same particles, moved.
TEST(Seed, APictureWiderThan4096PixelsSeedsAsANarrowOne) {
  const int shift = 4500;
  auto draw = [](int width, int left) {
    cv::Mat m = whiteSheet(width, 12);
    std::uint32_t state = 12345;
    for (int y = 2; y < 10; ++y)
      for (int x = 0; x < 1200; ++x) {
        state = state * 1664525u + 1013904223u;
        if ((state >> 24) % 4 == 0) m.at<std::uint8_t>(y, left + x) = 0;
      }
    return m;
  };
  const cv::Mat narrow = draw(1200, 0), wide = draw(1200 + shift, shift);
  SeedOptions o = optionsFor(narrow, 2), w = optionsFor(wide, 2);
  for (SeedOptions* x : {&o, &w}) {
    x->threshold = 128;  // Otsu's would see the wider sheet's extra paper
    x->polarity = LinePolarity::DarkOnLight;
  }
  const SeedResult a = seedOrFail(narrow, o), b = seedOrFail(wide, w);
  ASSERT_EQ(a.lines.size(), b.lines.size());
  for (std::size_t i = 0; i < a.lines.size(); ++i) {
    ASSERT_EQ(a.lines[i].particles.size(), b.lines[i].particles.size()) << i;
    for (std::size_t k = 0; k < a.lines[i].particles.size(); ++k) {
      EXPECT_NEAR(b.lines[i].particles[k].x() - shift, a.lines[i].particles[k].x(), 1e-6);
      EXPECT_NEAR(b.lines[i].particles[k].y(), a.lines[i].particles[k].y(), 1e-6);
    }
  }
}

TEST(Seed, APictureWithoutLinesIsRefused) {
  SeedResult r;
  r.scale = 42;  // untouched on failure
  std::string error;
  const cv::Mat blank = whiteSheet(100, 80);
  EXPECT_FALSE(seedFromImage(toGrey(blank), optionsFor(blank, 8), r, error));
  EXPECT_NE(error.find("no lines"), std::string::npos) << error;
  // Faint noise on a blank sheet is no drawing either.
  cv::Mat faint(100, 80, CV_8U);
  cv::randu(faint, 240, 250);
  error.clear();
  EXPECT_FALSE(seedFromImage(toGrey(faint), optionsFor(faint, 8), r, error));
  EXPECT_NE(error.find("no lines"), std::string::npos) << error;
  // Specks shorter than the spacing.
  cv::Mat specks = whiteSheet(100, 80);
  cv::circle(specks, {30, 30}, 1, cv::Scalar(0), cv::FILLED);
  cv::circle(specks, {60, 50}, 1, cv::Scalar(0), cv::FILLED);
  error.clear();
  EXPECT_FALSE(seedFromImage(toGrey(specks), optionsFor(specks, 8), r, error));
  EXPECT_NE(error.find("no lines"), std::string::npos) << error;
  EXPECT_EQ(r.scale, 42);
  EXPECT_TRUE(r.lines.empty());
}

TEST(Seed, BadOptionsAreRefusedWithAReason) {
  const cv::Mat m = whiteSheet(10, 10);
  SeedOptions o = optionsFor(m, 8);
  EXPECT_EQ(validate(o), "");
  o.spacing = 0;
  EXPECT_NE(validate(o).find("spacing"), std::string::npos);
  o.spacing = std::nan("");
  EXPECT_NE(validate(o).find("spacing"), std::string::npos);
  o = optionsFor(m, 8);
  o.threshold = 255;
  EXPECT_NE(validate(o).find("threshold"), std::string::npos);
  o = optionsFor(m, 8);
  o.placement = {false, -1, Vec2(0, 0)};
  EXPECT_NE(validate(o).find("scale"), std::string::npos);
  o = optionsFor(m, 8);
  o.spacing = 0.5;  // under a pixel of the picture
  SeedResult r;
  std::string error;
  EXPECT_FALSE(seedFromImage(toGrey(m), o, r, error));
  EXPECT_NE(error.find("spacing"), std::string::npos) << error;
}

}  // namespace
}  // namespace wp
