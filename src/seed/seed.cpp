#include "seed/seed.h"

#include "model/limits.h"
#include "model/picture_placement.h"
#include "seed/skeleton.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace wp {
namespace {

// Passes of [1/4 1/2 1/4] smoothing along a traced line: enough to take out the staircase of
// pixel centres (which makes a slanted line up to 8% too long), little enough to keep a
// corner within a pixel of where it was drawn.
constexpr int kSmoothingPasses = 4;

// A corner that smoothing leaves where it is (smooth): the line turns by more than 75° between
// its directions 3 points (pixels) either side.
constexpr std::size_t kCornerReach = 3;
constexpr double kCornerTurn = 75.0 * std::numbers::pi / 180.0;

// Two classes of grey closer than this are one ground with noise, not lines on a ground.
constexpr double kMinContrast = 24.0;

// The share of the picture's edge pixels on one side of the threshold that makes that side
// the ground (linesAreLight).
constexpr double kGroundEdgeShare = 0.9;

// Points in picture pixels, found by position: a uniform grid of linked lists.
class PointGrid {
 public:
  // Cells no smaller than `radius` (the largest distance asked about), and no more than
  // about four million of them, whatever the picture.
  PointGrid(int width, int height, double radius)
      : cell_(std::max(radius, std::sqrt(static_cast<double>(width) * height / 4e6))),
        cols_(static_cast<int>(width / cell_) + 1),
        rows_(static_cast<int>(height / cell_) + 1),
        head_(static_cast<std::size_t>(cols_) * static_cast<std::size_t>(rows_), -1) {}

  void add(const Vec2& p, int line, int index) {
    const std::size_t c = cellOf(p);
    points_.push_back({p, line, index, head_[c]});
    head_[c] = static_cast<int>(points_.size() - 1);
  }

  // True when a point other than those `skip` accepts lies closer than `radius` (at most
  // the radius the grid was made for).
  template <class Skip>
  bool anyCloser(const Vec2& p, double radius, Skip skip) const {
    const int cx = clampCol(p.x()), cy = clampRow(p.y());
    for (int y = std::max(0, cy - 1); y <= std::min(rows_ - 1, cy + 1); ++y) {
      for (int x = std::max(0, cx - 1); x <= std::min(cols_ - 1, cx + 1); ++x) {
        for (int i = head_[static_cast<std::size_t>(y) * static_cast<std::size_t>(cols_) +
                           static_cast<std::size_t>(x)];
             i >= 0; i = points_[static_cast<std::size_t>(i)].next) {
          const Entry& e = points_[static_cast<std::size_t>(i)];
          if ((e.p - p).squaredNorm() < radius * radius && !skip(e.line, e.index)) return true;
        }
      }
    }
    return false;
  }

 private:
  struct Entry {
    Vec2 p;
    int line, index, next;
  };
  int clampCol(double x) const { return std::clamp(static_cast<int>(x / cell_), 0, cols_ - 1); }
  int clampRow(double y) const { return std::clamp(static_cast<int>(y / cell_), 0, rows_ - 1); }
  std::size_t cellOf(const Vec2& p) const {
    return static_cast<std::size_t>(clampRow(p.y())) * static_cast<std::size_t>(cols_) +
           static_cast<std::size_t>(clampCol(p.x()));
  }

  double cell_;
  int cols_, rows_;
  std::vector<int> head_;
  std::vector<Entry> points_;
};

cv::Mat wrap(const GreyImage& image) {
  // OpenCV only reads it.
  return cv::Mat(image.height, image.width, CV_8U,
                 const_cast<std::uint8_t*>(image.pixels.data()));  // NOLINT
}

// A scan lit unevenly (darker towards a side or a corner) has no one grey that parts its ink
// from its paper everywhere. The paper's grey is measured in cells of an eighth of the
// picture's shorter side (at least 16 pixels): the 90th percentile of each, which is paper
// wherever there is some. Where it changes by kMinUnevenLight grey levels or more across the
// picture, but smoothly (no two neighbouring cells differ by more than a third of that, as
// the light of a lamp does and the edge of a filled shape does not), the picture is divided
// by the paper's grey, interpolated between the cells' centres, so that the paper is white
// everywhere. Otherwise (even paper, a silhouette, a logo) it is left as it is.
constexpr double kMinUnevenLight = 48.0;

bool evenOutLight(const cv::Mat& grey, cv::Mat& evened) {
  const int side = std::max(16, std::min(grey.cols, grey.rows) / 8);
  const int cols = (grey.cols + side - 1) / side, rows = (grey.rows + side - 1) / side;
  if (cols * rows < 4) return false;
  cv::Mat paper(rows, cols, CV_32F);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      const cv::Mat cell = grey(cv::Rect(c * side, r * side, std::min(side, grey.cols - c * side),
                                         std::min(side, grey.rows - r * side)));
      std::array<int, 256> histogram{};
      for (int y = 0; y < cell.rows; ++y) {
        const std::uint8_t* row = cell.ptr<std::uint8_t>(y);
        for (int x = 0; x < cell.cols; ++x) ++histogram[row[x]];
      }
      int v = 255;
      for (int below = static_cast<int>(cell.total()); v > 0; --v) {
        below -= histogram[static_cast<std::size_t>(v)];
        if (below <= 0.9 * static_cast<double>(cell.total())) break;
      }
      paper.at<float>(r, c) = static_cast<float>(std::max(v, 1));
    }
  double lo = 0, hi = 0;
  cv::minMaxLoc(paper, &lo, &hi);
  float jump = 0;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      if (c + 1 < cols)
        jump = std::max(jump, std::abs(paper.at<float>(r, c + 1) - paper.at<float>(r, c)));
      if (r + 1 < rows)
        jump = std::max(jump, std::abs(paper.at<float>(r + 1, c) - paper.at<float>(r, c)));
    }
  if (hi - lo < kMinUnevenLight || jump > (hi - lo) / 3) return false;
  cv::Mat light, g;
  cv::resize(paper, light, grey.size(), 0, 0, cv::INTER_LINEAR);
  grey.convertTo(g, CV_32F);
  cv::divide(g, light, g, 255.0);
  g.convertTo(evened, CV_8U);  // saturating: paper lighter than its cell's measure is white
  return true;
}

// Which side of the threshold `t` the lines are when nobody says: the other side from the
// one that holds nearly all of the picture's edge (the paper round a drawing, the white
// round a logo or a silhouette, however much of the picture the shape fills); when the
// edge is mixed (a drawing cut off by the picture's edge), the side that covers less of
// the picture. `light` and `dark`: how many pixels each side holds.
bool linesAreLight(const cv::Mat& grey, int t, double light, double dark) {
  double edge = 0, lightEdge = 0;
  auto see = [&](int x, int y) {
    edge += 1;
    lightEdge += grey.at<std::uint8_t>(y, x) > t ? 1 : 0;
  };
  for (int x = 0; x < grey.cols; ++x) {
    see(x, 0);
    see(x, grey.rows - 1);
  }
  for (int y = 1; y + 1 < grey.rows; ++y) {
    see(0, y);
    see(grey.cols - 1, y);
  }
  if (lightEdge >= kGroundEdgeShare * edge) return false;
  if (lightEdge <= (1 - kGroundEdgeShare) * edge) return true;
  return light < dark;
}

// Outline drawings: the line side of a threshold. Returns false when nothing stands out.
bool outlineMask(const GreyImage& image, const SeedOptions& options, seed::Mask& mask,
                 SeedResult& result, std::string& error) {
  cv::Mat grey = wrap(image);
  // Uneven light is evened out for dark lines, with the automatic threshold and with one
  // given by hand alike: a threshold is always a grey of the same picture, so that the
  // automatic one, which the import panel offers as the start of a hand-set one (and the
  // command line prints), gives the same lines when it is given by hand.
  if (cv::Mat evened; options.polarity != LinePolarity::LightOnDark && evenOutLight(grey, evened)) {
    grey = evened;
    result.lightEvened = true;
  }
  int t = options.threshold;
  if (t < 0) {
    cv::Mat ignored;
    t = static_cast<int>(cv::threshold(grey, ignored, 0, 255, cv::THRESH_BINARY | cv::THRESH_OTSU));
  }
  // Sizes and mean grey of the two sides: dark (<= t) and light (> t).
  std::array<double, 256> histogram{};
  for (int y = 0; y < grey.rows; ++y)
    for (int x = 0; x < grey.cols; ++x) histogram[grey.at<std::uint8_t>(y, x)] += 1;
  double dark = 0, light = 0, darkSum = 0, lightSum = 0;
  for (int v = 0; v < 256; ++v) {
    (v <= t ? dark : light) += histogram[static_cast<std::size_t>(v)];
    (v <= t ? darkSum : lightSum) += v * histogram[static_cast<std::size_t>(v)];
  }
  if (dark == 0 || light == 0 ||
      (options.threshold < 0 && lightSum / light - darkSum / dark < kMinContrast)) {
    error =
        "the picture has no lines: it is all one grey" +
        std::string(options.threshold < 0 ? " (or nearly)" : " on either side of the threshold");
    return false;
  }
  bool lightLines = false;
  switch (options.polarity) {
    case LinePolarity::Auto: lightLines = linesAreLight(grey, t, light, dark); break;
    case LinePolarity::DarkOnLight: lightLines = false; break;
    case LinePolarity::LightOnDark: lightLines = true; break;
  }
  result.threshold = t;
  result.lightLines = lightLines;
  mask = seed::Mask(image.width, image.height);
  for (int y = 0; y < image.height; ++y) {
    const std::uint8_t* row = grey.ptr<std::uint8_t>(y);
    std::uint8_t* m = &mask.at(0, y);
    for (int x = 0; x < image.width; ++x) m[x] = (row[x] > t) == lightLines;
  }
  return true;
}

// Photos: Canny edges after a blur that matches the spacing (detail finer than the spacing
// cannot be drawn with water anyway).
void edgeMask(const GreyImage& image, const SeedOptions& options, double spacingPx,
              seed::Mask& mask) {
  const double sigma = std::clamp(0.25 * spacingPx, 1.0, 4.0);
  cv::Mat blurred;
  cv::GaussianBlur(wrap(image), blurred, cv::Size(0, 0), sigma);
  // Canny thresholds are gradient magnitudes: measure what a step of one grey level gives
  // after this blur and Canny's 3x3 Sobel, so that edgeStrength is in grey levels.
  cv::Mat step(16, 32, CV_8U, cv::Scalar(0));
  step.colRange(16, 32).setTo(200);
  cv::Mat stepBlurred, dx;
  cv::GaussianBlur(step, stepBlurred, cv::Size(0, 0), sigma);
  cv::Sobel(stepBlurred, dx, CV_32F, 1, 0, 3);
  double perLevel = 0;
  cv::minMaxLoc(cv::abs(dx.row(8)), nullptr, &perLevel);
  perLevel /= 200.0;
  cv::Mat edges;
  const double high = options.edgeStrength * perLevel;
  cv::Canny(blurred, edges, 0.5 * high, high, 3, true);
  mask = seed::Mask(image.width, image.height);
  for (int y = 0; y < image.height; ++y) {
    const std::uint8_t* row = edges.ptr<std::uint8_t>(y);
    std::uint8_t* m = &mask.at(0, y);
    for (int x = 0; x < image.width; ++x) m[x] = row[x] != 0;
  }
}

// The mask with its frame as an OpenCV image (a view, no copy; read only).
cv::Mat framed(const seed::Mask& mask) {
  return cv::Mat(mask.height + 2, mask.stride, CV_8U, const_cast<std::uint8_t*>(mask.value.data()));
}

// Each pixel's Euclidean distance to the nearest zero pixel of `ink` (8-bit, CV_32F out), as
// cv::distanceTransform(DIST_L2, DIST_MASK_PRECISE) measures it. That of OpenCV 4.6 (Debian
// 12's) is wrong from the 4099th column on (opencv#22732, fixed in 4.7): zero pixels there
// get 1 and others are off, so that seeding a wider picture read outside its mask. Pictures
// that wide are measured here instead, exactly, in integers: each column's distance, then
// row by row the lower envelope of the parabolas it makes (Felzenszwalb and Huttenlocher,
// "Distance transforms of sampled functions"), as OpenCV does. Narrower ones are left to
// OpenCV, so that what they seed stays as it was.
constexpr int kOpenCvDistanceColumns = 4096;

cv::Mat distanceToPaper(const cv::Mat& ink) {
  cv::Mat out;
  if (ink.cols <= kOpenCvDistanceColumns) {
    cv::distanceTransform(ink, out, cv::DIST_L2, cv::DIST_MASK_PRECISE);
    return out;
  }
  const int rows = ink.rows, cols = ink.cols;
  // Farther than any distance within the picture: a column without paper.
  const std::int64_t far = 4 * (std::int64_t{rows} + cols) * (std::int64_t{rows} + cols);
  out.create(rows, cols, CV_32F);
  // Each column's distance to its nearest zero pixel, up and down, into `out` for now.
  std::vector<std::int64_t> run(static_cast<std::size_t>(cols), -1);  // -1: none yet
  for (int pass = 0; pass < 2; ++pass) {
    std::fill(run.begin(), run.end(), -1);
    for (int k = 0; k < rows; ++k) {
      const int y = pass == 0 ? k : rows - 1 - k;
      const std::uint8_t* in = ink.ptr<std::uint8_t>(y);
      float* o = out.ptr<float>(y);
      for (int x = 0; x < cols; ++x) {
        std::int64_t& r = run[static_cast<std::size_t>(x)];
        r = in[x] == 0 ? 0 : r < 0 ? -1 : r + 1;
        const float d = r < 0 ? -1.0f : static_cast<float>(r);
        if (pass == 0 || (d >= 0 && (o[x] < 0 || d < o[x]))) o[x] = d;
      }
    }
  }
  // Row by row: the lower envelope of x -> (x - p)^2 + f(p), its breaks kept as fractions.
  struct Break {
    std::int64_t num, den;  // den 0: minus infinity (num < 0) or plus infinity
  };
  auto before = [](const Break& a, const Break& b) {  // a < b
    if (a.den == 0 || b.den == 0) return (a.den == 0 && a.num < 0) || (b.den == 0 && b.num > 0);
    return a.num * b.den < b.num * a.den;
  };
  std::vector<std::int64_t> f(static_cast<std::size_t>(cols));
  std::vector<int> v(static_cast<std::size_t>(cols));
  std::vector<Break> z(static_cast<std::size_t>(cols) + 1);
  for (int y = 0; y < rows; ++y) {
    float* o = out.ptr<float>(y);
    for (int x = 0; x < cols; ++x) {
      const auto d = static_cast<std::int64_t>(o[x]);
      f[static_cast<std::size_t>(x)] = o[x] < 0 ? far : d * d;
    }
    auto at = [&](std::size_t i) {
      return f[i] + static_cast<std::int64_t>(i) * static_cast<std::int64_t>(i);
    };
    std::size_t k = 0;
    v[0] = 0;
    z[0] = {-1, 0};
    z[1] = {1, 0};
    for (std::size_t q = 1; q < static_cast<std::size_t>(cols); ++q) {
      for (;; --k) {
        const auto p = static_cast<std::size_t>(v[k]);
        const Break s{at(q) - at(p), 2 * static_cast<std::int64_t>(q - p)};
        if (before(z[k], s)) {
          ++k;
          v[k] = static_cast<int>(q);
          z[k] = s;
          z[k + 1] = {1, 0};
          break;
        }
      }
    }
    k = 0;
    for (std::size_t q = 0; q < static_cast<std::size_t>(cols); ++q) {
      while (before(z[k + 1], Break{static_cast<std::int64_t>(q), 1})) ++k;
      const auto p = static_cast<std::size_t>(v[k]);
      const auto dx = static_cast<std::int64_t>(q) - static_cast<std::int64_t>(p);
      o[q] = std::sqrt(static_cast<float>(dx * dx + f[p]));
    }
  }
  return out;
}

// Filled areas of ink hollowed to their outlines (SeedFill): where the ink is locally
// wider than 3 spacings (its distance transform passes 1.5 S + 0.5, over at least the area of
// a disc of radius S), that part of the ink is an area. The distance transform measures to
// the centre of the nearest paper pixel, half a pixel beyond the ink's edge: a line 7 pixels
// wide reaches 4 in its middle pixel, and at a spacing of 2.5 (bold text) it is 2.8 spacings
// wide, a line. Its pixels within 1.5 S and a pixel of such a core are removed from the mask, all
// but those next to the paper, a ring one or two pixels wide that thinning turns into the outline;
// thinner lines that leave the area stay as they are and join the ring. A marker line 14 pixels
// wide at the default spacing (5) stays one line: it reaches 7 (its middle pixels), under
// 1.5 S + 0.5 = 8. With SeedFill::Outline all the ink is area.
void hollowFilledAreas(seed::Mask& mask, SeedFill fill, double spacingPx) {
  if (fill == SeedFill::Skeleton) return;
  const int w = mask.width, h = mask.height;
  const cv::Mat ink = framed(mask)(cv::Rect(1, 1, w, h)) != 0;  // 255 on the lines
  cv::Mat area;
  if (fill == SeedFill::Outline) {
    area = ink;
  } else {
    const cv::Mat inside = distanceToPaper(ink);
    // Cores: the parts over 1.5 S from the paper's edge, each at least a disc of radius S.
    // Where thick lines cross, the ink is a little wider too, but only over a few pixels.
    cv::Mat wide = inside > 1.5 * spacingPx + 0.5, labels, stats, centroids;
    cv::connectedComponentsWithStats(wide, labels, stats, centroids, 8, CV_32S);
    const double least = 3.14159265 * spacingPx * spacingPx;
    cv::Mat core(h, w, CV_8U, cv::Scalar(0));
    bool any = false;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        if (const int l = labels.at<int>(y, x);
            l > 0 && stats.at<int>(l, cv::CC_STAT_AREA) >= least) {
          core.at<std::uint8_t>(y, x) = 255;
          any = true;
        }
    if (!any) return;
    // Grown back by 1.5 S and a pixel: what the core's measure left out (half a pixel) and
    // the pixel grid of the disc (half a pixel), so that the sharp corners of an area are in it.
    const int r = static_cast<int>(std::ceil(1.5 * spacingPx + 1.0));
    cv::dilate(core, area,
               cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * r + 1, 2 * r + 1)));
    area &= ink;
  }
  cv::Mat paper = ~ink, nearPaper;
  cv::dilate(paper, nearPaper, cv::Mat(), cv::Point(-1, -1), 1, cv::BORDER_CONSTANT, 255);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (area.at<std::uint8_t>(y, x) && !nearPaper.at<std::uint8_t>(y, x)) mask.at(x, y) = 0;
}

// Each pixel's distance to the paper (0 off the line), laid out as Mask::value.
std::vector<float> reachToPaper(const seed::Mask& mask) {
  const cv::Mat inside = distanceToPaper(framed(mask) != 0);
  return std::vector<float>(inside.begin<float>(), inside.end<float>());
}

// How far from p, along the unit vector d, the line ends: the first point outside it, in
// quarter-pixel steps; -1 when it goes on beyond `limit`.
double distanceToEdge(const seed::Mask& m, const Vec2& p, const Vec2& d, double limit) {
  for (double t = 0; t <= limit; t += 0.25) {
    const Vec2 q = p + t * d;
    const int x = static_cast<int>(std::floor(q.x())), y = static_cast<int>(std::floor(q.y()));
    if (x < 0 || y < 0 || x >= m.width || y >= m.height || !m.value[m.index(x, y)])
      return std::max(0.0, t - 0.125);
  }
  return -1;
}

Vec2 perpendicular(const Vec2& d) {
  return {-d.y(), d.x()};
}

// A line's last pixel this far from the paper, or farther, is the end of a stroke, not a hook
// into a corner (extendFreeEnds).
constexpr float kThinStrokeEnd = 2.0f;

// Thinning eats into the end of a thick stroke: the centre line stops short of the stroke's
// end by up to half its width, and where the stroke is cut off at a slant its last pixels
// bend away into a corner of the cut. Where a line ends freely a pixel from the paper (in
// such a corner; kThinStrokeEnd), those last pixels (the ones nearer the paper than three
// quarters of the line's half width there, and a pixel nearer at least) are taken off, and
// the line is carried on straight, the way it went, to half a width short of the drawn end,
// which is where the stroke's centre line ends (for a round cap, exactly).
void extendFreeEnds(seed::PixelLine& line, const seed::Mask& drawnLines,
                    const std::vector<float>& reach, double lineWidth) {
  const double limit = 3 * lineWidth + 4;
  auto reachAt = [&](const Vec2& q) {
    return reach[drawnLines.index(static_cast<int>(q.x()), static_cast<int>(q.y()))];
  };
  for (int side = 0; side < 2; ++side) {
    std::vector<Vec2>& p = line.points;
    if (!line.freeEnd[static_cast<std::size_t>(side)] || p.size() < 3) continue;
    const std::size_t n = p.size();
    const std::size_t back =
        std::min(n - 1, static_cast<std::size_t>(std::max(2.0, 1.5 * lineWidth)));
    auto at = [&](std::size_t k) -> const Vec2& { return side == 0 ? p[k] : p[n - 1 - k]; };
    float halfWidth = 0;
    for (std::size_t k = 0; k <= back; ++k) halfWidth = std::max(halfWidth, reachAt(at(k)));
    std::size_t bent = 0;  // the pixels that bend off at the end
    while (bent < back / 2 && reachAt(at(bent)) < std::min(0.75f * halfWidth, halfWidth - 1))
      ++bent;
    // A line that ends a pixel from the paper has bent into a corner of its stroke's end;
    // one that ends farther in (two pixels or more) ends a thinner stroke of its own, which
    // stays whole: the foot of a t, the hook of an f, in bold text about 4 pixels thick.
    if (reachAt(at(0)) >= kThinStrokeEnd) bent = 0;
    const std::size_t inner = std::min(n - 1, bent + back);
    const Vec2 end = at(bent), inside = at(inner);
    if ((end - inside).norm() == 0) continue;
    const Vec2 d = (end - inside).normalized();
    const double ahead = distanceToEdge(drawnLines, end, d, limit);
    const double a = distanceToEdge(drawnLines, inside, perpendicular(d), limit);
    const double b = distanceToEdge(drawnLines, inside, -perpendicular(d), limit);
    if (ahead < 0 || a < 0 || b < 0) continue;
    const double extension = std::max(0.0, std::min(ahead - 0.5 * (a + b), lineWidth));
    if (bent == 0 && extension < 0.5) continue;
    std::vector<Vec2> more;
    for (double t = 1; t < extension; t += 1) more.push_back(end + t * d);
    if (extension > 0) more.push_back(end + extension * d);
    if (side == 0) {
      p.erase(p.begin(), p.begin() + static_cast<std::ptrdiff_t>(bent));
      p.insert(p.begin(), more.rbegin(), more.rend());
    } else {
      p.erase(p.end() - static_cast<std::ptrdiff_t>(bent), p.end());
      p.insert(p.end(), more.begin(), more.end());
    }
  }
}

// Moves each particle across its line to the middle between the line's two edges: the
// traced centre line can sit up to a pixel off (thinning's bias on thick curves, the
// pixel grid). Left alone where the edges are not clear, such as near a junction.
void centreAcross(std::vector<Vec2>& particles, bool closed, const seed::Mask& drawnLines,
                  double lineWidth) {
  const std::size_t n = particles.size();
  if (n < 2) return;
  const double limit = 1.5 * lineWidth + 3;
  const std::vector<Vec2> before = particles;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& prev = i > 0 ? before[i - 1] : (closed ? before[n - 1] : before[i]);
    const Vec2& next = i + 1 < n ? before[i + 1] : (closed ? before[0] : before[i]);
    if ((next - prev).norm() == 0) continue;
    const Vec2 across = perpendicular((next - prev).normalized());
    const double a = distanceToEdge(drawnLines, before[i], across, limit);
    const double b = distanceToEdge(drawnLines, before[i], -across, limit);
    // Thin lines are centred by thinning already; a width far from the usual one means
    // the edge found is another line's.
    if (a < 0 || b < 0 || a + b < 3 || a + b > 1.3 * lineWidth + 1.5) continue;
    const double shift = 0.5 * (a - b);
    if (std::abs(shift) <= 1.5) particles[i] = before[i] + shift * across;
  }
}

std::size_t countLine(const seed::Mask& mask) {
  return static_cast<std::size_t>(std::count(mask.value.begin(), mask.value.end(), 1));
}

void smooth(std::vector<Vec2>& p, bool closed) {
  const std::size_t n = p.size();
  if (n < 3) return;
  // Sharp corners (the points of a w, a V, a Z) stay where they are, as the ends of an open
  // line do: smoothing across one cuts it, by up to 2 pixels on strokes 4 to 6 pixels wide.
  // A corner turns by more than kCornerTurn between the directions kCornerReach points
  // either side of it, by more than its neighbours do, and by not much more (half as much
  // again) between the directions twice as far either side: a bend of a curve (a small
  // ring, a letter's counter) turns twice as much over twice the length, a corner as much.
  const std::size_t k = kCornerReach;
  auto turnOver = [&](std::size_t i, std::size_t reach) {
    if (closed ? n < 4 * k + 1 : (i < reach || i + reach >= n)) return 0.0;
    const Vec2 in = p[i] - p[(i + n - reach) % n], out = p[(i + reach) % n] - p[i];
    if (in.norm() == 0 || out.norm() == 0) return 0.0;
    return std::acos(std::clamp(in.normalized().dot(out.normalized()), -1.0, 1.0));
  };
  std::vector<double> turn(n);
  for (std::size_t i = 0; i < n; ++i) turn[i] = turnOver(i, k);
  std::vector<bool> fixed(n, false);
  for (std::size_t i = 0; i < n; ++i) {
    const bool end = !closed && (i == 0 || i == n - 1);
    const double before = turn[(i + n - 1) % n], after = turn[(i + 1) % n];
    const double wide = turnOver(i, 2 * k);  // 0 where the line is too short to tell
    fixed[i] = end || (turn[i] > kCornerTurn && turn[i] >= before && turn[i] > after && wide > 0 &&
                       wide < 1.5 * turn[i]);
  }
  std::vector<Vec2> q(n);
  for (int pass = 0; pass < kSmoothingPasses; ++pass) {
    for (std::size_t i = 0; i < n; ++i) {
      if (fixed[i]) {
        q[i] = p[i];
        continue;
      }
      const Vec2& a = p[(i + n - 1) % n];
      const Vec2& b = p[(i + 1) % n];
      q[i] = 0.25 * a + 0.5 * p[i] + 0.25 * b;
    }
    p.swap(q);
  }
}

// Cumulative arc length at each point of an open polyline.
std::vector<double> arcLengths(const std::vector<Vec2>& p) {
  std::vector<double> s(p.size(), 0.0);
  for (std::size_t i = 1; i < p.size(); ++i) s[i] = s[i - 1] + (p[i] - p[i - 1]).norm();
  return s;
}

// The point at arc length `at` (clamped to the polyline), searching forward from `segment`.
Vec2 pointAt(const std::vector<Vec2>& p, const std::vector<double>& s, double at,
             std::size_t& segment) {
  while (segment + 2 < p.size() && s[segment + 1] < at) ++segment;
  const double len = s[segment + 1] - s[segment];
  const double t = len > 0 ? std::clamp((at - s[segment]) / len, 0.0, 1.0) : 0.0;
  return p[segment] + t * (p[segment + 1] - p[segment]);
}

// Particles exactly `spacing` apart along [from, to] of the polyline, as many as fit with
// the room each end asks for beyond the last particle. A free end, where the stroke stops,
// gets a quarter to three quarters of a spacing: each particle stands for S of line, so a
// piece with two free ends gets n = round(length / S), centred. An end that is `held` (cut
// where the line comes near particles already placed: it meets or crosses a longer line)
// gets at most half a spacing, down to none, and a piece held at both ends floor(length / S)
// + 1: the water must reach the line it joins, and a piece cut there starts 0.5 S + 1 px from
// that line's particles already, which a centred placement would push up to three quarters
// of a spacing farther. (The end of a line placed first at a junction is not held: nothing is
// there yet to reach.) Two pieces of one line either side of a short cut may each put a
// particle at their end; enforceMinDistance keeps one of two closer than S/2. Exact spacing
// even on a short piece, which equal division (length / n) could not give: 1.5 S in two
// would be 0.75 S apart.
std::vector<Vec2> evenlyOnPiece(const std::vector<Vec2>& p, const std::vector<double>& s,
                                double from, double to, double spacing,
                                std::array<bool, 2> held = {false, false}) {
  if (p.size() == 1) return {p[0]};
  const double length = to - from;
  // The least and most room beyond the first particle (index 0) and the last (1).
  auto leastAt = [&](bool h) { return h ? 0.0 : 0.25 * spacing; };
  auto mostAt = [&](bool h) { return h ? 0.5 * spacing : 0.75 * spacing; };
  const std::array<double, 2> least = {leastAt(held[0]), leastAt(held[1])};
  const std::array<double, 2> most = {mostAt(held[0]), mostAt(held[1])};
  const int n =
      std::max(1, static_cast<int>(std::floor((length - least[0] - least[1]) / spacing)) + 1);
  const double rest = length - (n - 1) * spacing;  // shared by the two ends
  const double lo = std::max(least[0], rest - most[1]), hi = std::min(most[0], rest - least[1]);
  const double first = from + (lo <= hi ? 0.5 * (lo + hi) : 0.5 * rest);
  std::vector<Vec2> out;
  out.reserve(static_cast<std::size_t>(n));
  std::size_t segment = 0;
  for (int k = 0; k < n; ++k) out.push_back(pointAt(p, s, first + k * spacing, segment));
  return out;
}

struct Placed {
  std::vector<Vec2> particles;  // picture pixels
  bool closed = false;
};

// Places particles along each line, longest line first. Where a line comes within
// `keepOut` of particles already placed (it meets or crosses a longer line), it is cut
// there and the pieces are seeded on their own: no pile-up at junctions.
std::vector<Placed> placeAlongLines(std::vector<seed::PixelLine>& lines, int width, int height,
                                    double spacing, double keepOut) {
  PointGrid grid(width, height, keepOut);
  std::vector<Placed> placed;
  auto none = [](int, int) { return false; };
  for (seed::PixelLine& line : lines) {
    std::vector<Vec2>& p = line.points;
    std::vector<bool> free(p.size());
    bool allFree = true;
    for (std::size_t i = 0; i < p.size(); ++i) {
      free[i] = !grid.anyCloser(p[i], keepOut, none);
      allFree = allFree && free[i];
    }
    std::vector<Placed> pieces;
    if (line.closed && allFree && p.size() >= 3) {
      // A ring: n = round(length / S) particles, length / n apart all the way round,
      // the closure included.
      std::vector<Vec2> loop = p;
      loop.push_back(p.front());
      const std::vector<double> s = arcLengths(loop);
      const int n = static_cast<int>(std::lround(s.back() / spacing));
      if (n >= 3) {
        Placed ring{{}, true};
        std::size_t segment = 0;
        for (int k = 0; k < n; ++k)
          ring.particles.push_back(pointAt(loop, s, k * s.back() / n, segment));
        pieces.push_back(std::move(ring));
      } else {
        pieces.push_back({evenlyOnPiece(loop, s, 0, s.back(), spacing), false});
      }
    } else {
      std::vector<Vec2> open = p;
      std::vector<bool> openFree = free;
      if (line.closed) {
        // A ring cut somewhere: start at a cut, go all the way round to it again.
        const auto cut =
            static_cast<std::size_t>(std::find(free.begin(), free.end(), false) - free.begin());
        std::rotate(open.begin(), open.begin() + static_cast<std::ptrdiff_t>(cut), open.end());
        std::rotate(openFree.begin(), openFree.begin() + static_cast<std::ptrdiff_t>(cut),
                    openFree.end());
        open.push_back(open.front());
        openFree.push_back(openFree.front());
      }
      const std::vector<double> s = arcLengths(open);
      for (std::size_t i = 0; i < open.size();) {
        if (!openFree[i]) {
          ++i;
          continue;
        }
        std::size_t j = i;
        while (j + 1 < open.size() && openFree[j + 1]) ++j;
        // Held where cut: the point next to the piece's end is near particles placed. A
        // ring cut open starts and ends at cuts.
        const bool heldAtFirst = i > 0 || line.closed;
        const bool heldAtLast = j + 1 < open.size() || line.closed;
        pieces.push_back(
            {evenlyOnPiece(open, s, s[i], s[j], spacing, {heldAtFirst, heldAtLast}), false});
        i = j + 1;
      }
    }
    for (Placed& piece : pieces) {
      for (std::size_t k = 0; k < piece.particles.size(); ++k) {
        grid.add(piece.particles[k], static_cast<int>(placed.size()), static_cast<int>(k));
      }
      placed.push_back(std::move(piece));
    }
  }
  return placed;
}

// Dots: a blot of ink too small to have a line of a spacing's length (the dot of an i or a
// full stop in small text) but covering at least a quarter of a spacing squared gets one particle
// at its centre, where no line's particle is within three quarters of a spacing of it (the dot
// stands apart from the stem of its i). Smaller specks (noise in a scan) are dropped. A blot
// wider than that which no line gave any water (a square 2 to 5 spacings across thins to
// nothing a spacing long, or to an X of spurs) is not lost either: up to 3 S across, a line's
// width, one particle at its centre; wider, its outline as a ring.
void addDots(std::vector<Placed>& placed, const seed::Mask& drawnLines, double spacing,
             double keepOut) {
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(framed(drawnLines) != 0, labels, stats, centroids,
                                                 8, CV_32S);
  PointGrid grid(drawnLines.width + 2, drawnLines.height + 2, spacing);
  std::vector<bool> watered(static_cast<std::size_t>(n), false);
  for (const Placed& line : placed)
    for (const Vec2& p : line.particles) {
      const Vec2 q = p + Vec2(1, 1);  // in the framed mask
      grid.add(q, 0, 0);
      const int x = std::clamp(static_cast<int>(q.x()), 0, labels.cols - 1);
      const int y = std::clamp(static_cast<int>(q.y()), 0, labels.rows - 1);
      watered[static_cast<std::size_t>(labels.at<int>(y, x))] = true;
    }
  const auto none = [](int, int) { return false; };
  std::vector<seed::PixelLine> outlines;
  for (int l = 1; l < n; ++l) {
    const int w = stats.at<int>(l, cv::CC_STAT_WIDTH), h = stats.at<int>(l, cv::CC_STAT_HEIGHT);
    if (stats.at<int>(l, cv::CC_STAT_AREA) < 0.25 * spacing * spacing) continue;
    const bool dot = std::max(w, h) <= 2 * spacing;
    const bool dry = !watered[static_cast<std::size_t>(l)];
    if (!dot && !dry) continue;
    // Centroids are of pixel indices in the framed mask: pixel (x, y) of the picture is
    // (x + 1, y + 1) there, its centre at (x + 0.5, y + 0.5) in picture coordinates.
    const Vec2 framedCentre(centroids.at<double>(l, 0) + 0.5, centroids.at<double>(l, 1) + 0.5);
    if (dot && grid.anyCloser(framedCentre, 0.75 * spacing, none)) continue;
    if (dot || std::max(w, h) <= 3 * spacing) {
      placed.push_back({{framedCentre - Vec2(1, 1)}, false});
      continue;
    }
    const cv::Rect box(stats.at<int>(l, cv::CC_STAT_LEFT), stats.at<int>(l, cv::CC_STAT_TOP), w, h);
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(labels(box) == l, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
    const auto longest =
        std::max_element(contours.begin(), contours.end(),
                         [](const auto& a, const auto& b) { return a.size() < b.size(); });
    if (longest == contours.end()) continue;
    seed::PixelLine ring;
    ring.closed = true;
    for (const cv::Point& c : *longest)  // pixel centres, in picture coordinates
      ring.points.push_back(Vec2(box.x + c.x - 1 + 0.5, box.y + c.y - 1 + 0.5));
    outlines.push_back(std::move(ring));
  }
  for (Placed& ring :
       placeAlongLines(outlines, drawnLines.width, drawnLines.height, spacing, keepOut))
    placed.push_back(std::move(ring));
}

// The promise, kept whatever the drawing: no two particles closer than `minDistance` except
// neighbours along a line. A line that folds back on itself is cut where it would break it.
std::vector<Placed> enforceMinDistance(const std::vector<Placed>& in, int width, int height,
                                       double minDistance) {
  PointGrid grid(width, height, std::max(minDistance, 1.0));
  std::vector<Placed> out;
  for (const Placed& line : in) {
    // Piece j of this line is known to the grid as line `base + j`.
    const int base = static_cast<int>(out.size());
    std::vector<Placed> pieces = {{{}, line.closed}};
    bool cut = false;
    for (std::size_t k = 0; k < line.particles.size(); ++k) {
      Placed& current = pieces.back();
      const int id = base + static_cast<int>(pieces.size()) - 1;
      const int prev = static_cast<int>(current.particles.size()) - 1;
      const bool closing = line.closed && !cut && k + 1 == line.particles.size();
      const auto neighbour = [&](int l, int i) {
        return (l == id && i == prev) || (closing && l == base && i == 0);
      };
      if (grid.anyCloser(line.particles[k], minDistance, neighbour)) {
        cut = true;
        pieces.front().closed = false;
        if (!current.particles.empty()) pieces.push_back({{}, false});
        continue;
      }
      grid.add(line.particles[k], id, static_cast<int>(current.particles.size()));
      current.particles.push_back(line.particles[k]);
    }
    for (Placed& piece : pieces) {
      if (!piece.particles.empty()) out.push_back(std::move(piece));
    }
  }
  return out;
}

}  // namespace

const char* seedFillName(SeedFill fill) {
  switch (fill) {
    case SeedFill::Outline: return "outline";
    case SeedFill::Skeleton: return "skeleton";
    case SeedFill::Auto: break;
  }
  return "auto";
}

std::optional<SeedFill> parseSeedFill(std::string_view name) {
  for (const SeedFill f : {SeedFill::Auto, SeedFill::Outline, SeedFill::Skeleton})
    if (name == seedFillName(f)) return f;
  return std::nullopt;
}

std::size_t SeedResult::particleCount() const {
  std::size_t n = 0;
  for (const SeedLine& line : lines) n += line.particles.size();
  return n;
}

std::string validate(const SeedOptions& o) {
  auto bad = [](double v) { return !std::isfinite(v); };
  if (bad(o.spacing) || o.spacing <= 0) return "the spacing must be a number greater than 0";
  if (o.threshold < -1 || o.threshold > 254)
    return "the threshold must be a grey level from 0 to 254 (or automatic)";
  if (bad(o.edgeStrength) || o.edgeStrength <= 0 || o.edgeStrength > 255)
    return "the edge strength must be more than 0 and at most 255 grey levels";
  if (bad(o.minLineLength)) return "the shortest line length must be a number";
  if (o.canvas.width < 1 || o.canvas.height < 1 || o.canvas.width > kMaxCanvasSide ||
      o.canvas.height > kMaxCanvasSide)
    return "the canvas must be from 1 to " + std::to_string(kMaxCanvasSide) + " units a side";
  if (!o.placement.fit) {
    if (bad(o.placement.scale) || o.placement.scale <= 0) return "the scale must be greater than 0";
    if (bad(o.placement.offset.x()) || bad(o.placement.offset.y()))
      return "the offset must be finite";
  }
  return "";
}

namespace {

// The picture's scale and offset on the canvas, in `result`, and the spacing in picture
// pixels; false with the reason in `error` for options or a picture that cannot be seeded.
bool scaleOnCanvas(const GreyImage& image, const SeedOptions& options, SeedResult& result,
                   double& spacing, std::string& error) {
  if (const std::string why = validate(options); !why.empty()) {
    error = why;
    return false;
  }
  if (image.width <= 0 || image.height <= 0 ||
      image.pixels.size() !=
          static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height)) {
    error = "the picture has no pixels";
    return false;
  }
  if (options.placement.fit) {
    const PicturePlacement fitted = fitPicture(options.canvas, image.width, image.height);
    result.scale = fitted.scale;
    result.offset = fitted.offset;
  } else {
    result.scale = options.placement.scale;
    result.offset = options.placement.offset;
  }
  spacing = options.spacing / result.scale;  // in picture pixels
  if (spacing < 1.0) {
    error = "the spacing is less than one pixel of the picture at this scale; make it at least " +
            std::to_string(result.scale);
    return false;
  }
  return true;
}

// The centre lines of a mask's strokes, longest first, none shorter than minLength (pixels).
struct TracedLines {
  std::vector<seed::PixelLine> lines;
  seed::Mask drawn;  // for an outline drawing, the lines as drawn: particles centre across them
  double lineWidth = 1.0;
};

TracedLines traceLines(seed::Mask& mask, const SeedOptions& options, double spacing,
                       double minLength) {
  TracedLines traced;
  const bool outline = options.mode == SeedMode::Outline;
  if (outline) hollowFilledAreas(mask, options.fill, spacing);
  const std::size_t area = countLine(mask);
  if (outline) traced.drawn = mask;  // what particles are centred across: the outlines too
  seed::thinToCentreLines(mask);
  const std::size_t centre = countLine(mask);
  // Line width from area = length x width; thinning leaves spurs about that long at the
  // corners of thick strokes.
  traced.lineWidth = centre > 0 ? static_cast<double>(area) / static_cast<double>(centre) : 1.0;
  std::vector<float> reach;
  if (outline) reach = reachToPaper(traced.drawn);
  std::vector<seed::PixelLine> lines =
      seed::traceCentreLines(mask, traced.lineWidth + 2.0, outline ? &reach : nullptr);

  std::vector<std::pair<double, std::size_t>> byLength;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (outline) extendFreeEnds(lines[i], traced.drawn, reach, traced.lineWidth);
    smooth(lines[i].points, lines[i].closed);
    std::vector<double> s = arcLengths(lines[i].points);
    double length = s.back();
    if (lines[i].closed && lines[i].points.size() > 1)
      length += (lines[i].points.back() - lines[i].points.front()).norm();
    if (length >= minLength) byLength.push_back({-length, i});
  }
  std::sort(byLength.begin(), byLength.end());
  for (const auto& [negLength, i] : byLength) traced.lines.push_back(std::move(lines[i]));
  return traced;
}

// Particles a spacing apart along the lines (pixels), centred across an outline's strokes
// with dots for its specks, and none nearer than half a spacing to another.
std::vector<Placed> placeOnLines(TracedLines& traced, const GreyImage& image, bool outline,
                                 double spacing) {
  // Half a spacing plus a pixel for the line's own raggedness: pieces cut at a junction
  // start about a spacing from the particles of the line they meet.
  const double keepOut = 0.5 * spacing + 1.0;
  std::vector<Placed> along =
      placeAlongLines(traced.lines, image.width, image.height, spacing, keepOut);
  if (outline) {
    for (Placed& p : along) centreAcross(p.particles, p.closed, traced.drawn, traced.lineWidth);
    addDots(along, traced.drawn, spacing, keepOut);
  }
  return enforceMinDistance(along, image.width, image.height, 0.5 * spacing);
}

// The placed particles on the canvas, as result.lines; false with the reason in `error`
// for none, or more than a painting holds.
bool keepPlaced(const std::vector<Placed>& placed, double minLength, SeedResult& result,
                std::string& error) {
  std::size_t total = 0;
  for (const Placed& p : placed) total += p.particles.size();
  if (total == 0) {
    error = "the picture has no lines long enough to seed (at least " +
            std::to_string(minLength * result.scale) + " units)";
    return false;
  }
  if (total > kMaxParticles) {
    error = "seeding would make " + std::to_string(total) + " particles, more than the limit of " +
            std::to_string(kMaxParticles) + "; use a larger spacing";
    return false;
  }
  for (const Placed& p : placed) {
    SeedLine line;
    line.closed = p.closed;
    line.particles.reserve(p.particles.size());
    for (const Vec2& q : p.particles) line.particles.push_back(result.offset + result.scale * q);
    result.lines.push_back(std::move(line));
  }
  return true;
}

}  // namespace

bool seedFromImage(const GreyImage& image, const SeedOptions& options, SeedResult& out,
                   std::string& error) {
  SeedResult result;
  double spacing = 0;  // in picture pixels
  if (!scaleOnCanvas(image, options, result, spacing, error)) return false;
  seed::Mask mask;
  const bool outline = options.mode == SeedMode::Outline;
  if (outline) {
    if (!outlineMask(image, options, mask, result, error)) return false;
  } else {
    edgeMask(image, options, spacing, mask);
  }
  const double minLength = (options.minLineLength >= 0 ? options.minLineLength
                                                       : options.spacing * (outline ? 1.0 : 3.0)) /
                           result.scale;
  TracedLines traced = traceLines(mask, options, spacing, minLength);
  if (!keepPlaced(placeOnLines(traced, image, outline, spacing), minLength, result, error))
    return false;
  out = std::move(result);
  return true;
}

Particles seedWater(const SeedResult& seed) {
  Particles water;
  RegionId region = 0;
  for (const SeedLine& line : seed.lines) {
    for (const Vec2& p : line.particles) water.add(p, region++);
  }
  return water;
}

}  // namespace wp
