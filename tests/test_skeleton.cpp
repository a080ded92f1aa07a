// Thinning and tracing on their own (src/seed/skeleton.h): topology kept, one-pixel lines,
// spurs dropped, junctions joined straight on.
#include "seed/skeleton.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include <bit>

namespace wp::seed {
namespace {

Mask fromDrawing(const cv::Mat& ink) {
  Mask m(ink.cols, ink.rows);
  for (int y = 0; y < ink.rows; ++y)
    for (int x = 0; x < ink.cols; ++x) m.at(x, y) = ink.at<std::uint8_t>(y, x) != 0;
  return m;
}

int neighbours(Mask& m, int x, int y) {
  int n = 0;
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) n += (dx || dy) && m.at(x + dx, y + dy);
  return n;
}

TEST(Skeleton, ThinningLeavesOnePixelLinesWithTheirEnds) {
  cv::Mat ink(200, 300, CV_8U, cv::Scalar(0));
  cv::line(ink, {30, 100}, {270, 60}, cv::Scalar(255), 11);
  Mask m = fromDrawing(ink);
  thinToCentreLines(m);
  int ends = 0, inner = 0, other = 0;
  for (int y = 0; y < m.height; ++y) {
    for (int x = 0; x < m.width; ++x) {
      if (!m.at(x, y)) continue;
      const int n = neighbours(m, x, y);
      (n == 1 ? ends : n == 2 ? inner : other) += 1;
    }
  }
  EXPECT_EQ(other, 0);  // no junctions, no blobs
  EXPECT_GE(ends, 2);   // the two ends (and perhaps the tips of short spurs)
  EXPECT_GT(inner, 200);
}

TEST(Skeleton, ARingStaysALoop) {
  cv::Mat ink(200, 200, CV_8U, cv::Scalar(0));
  cv::circle(ink, {100, 100}, 60, cv::Scalar(255), 13);
  Mask m = fromDrawing(ink);
  thinToCentreLines(m);
  const std::vector<PixelLine> lines = traceCentreLines(m, 15);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_TRUE(lines[0].closed);
  // Raw pixel centres: thinning a thick curve leaves them up to 1.5 pixels off (the seed's
  // smoothing and centring across the line bring particles within one).
  for (const Vec2& p : lines[0].points) EXPECT_NEAR((p - Vec2(100.5, 100.5)).norm(), 60, 2.0);
}

TEST(Skeleton, SpursAtTheCornersOfThickStrokesAreDropped) {
  cv::Mat ink(200, 300, CV_8U, cv::Scalar(0));
  cv::rectangle(ink, {40, 80}, {260, 100}, cv::Scalar(255), cv::FILLED);  // square ends
  Mask m = fromDrawing(ink);
  thinToCentreLines(m);
  const std::vector<PixelLine> lines = traceCentreLines(m, 23);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_FALSE(lines[0].closed);
  EXPECT_TRUE(lines[0].freeEnd[0]);
  EXPECT_TRUE(lines[0].freeEnd[1]);
  for (const Vec2& p : lines[0].points) EXPECT_NEAR(p.y(), 90.5, 1.0);
}

TEST(Skeleton, AtAJunctionTheStraightestBranchesAreOneLine) {
  cv::Mat ink(300, 300, CV_8U, cv::Scalar(0));
  cv::line(ink, {20, 100}, {280, 100}, cv::Scalar(255), 7);   // the bar of a T
  cv::line(ink, {150, 100}, {150, 280}, cv::Scalar(255), 7);  // its stem
  Mask m = fromDrawing(ink);
  thinToCentreLines(m);
  const std::vector<PixelLine> lines = traceCentreLines(m, 9);
  ASSERT_EQ(lines.size(), 2u);
  const PixelLine& bar = lines[0].points.size() > lines[1].points.size() ? lines[0] : lines[1];
  const PixelLine& stem = &bar == &lines[0] ? lines[1] : lines[0];
  EXPECT_GT(bar.points.size(), 240u);
  for (const Vec2& p : bar.points) EXPECT_NEAR(p.y(), 100.5, 1.5);
  // The stem ends freely at the bottom and at the bar at the top.
  const bool bottomFirst = stem.points.front().y() > stem.points.back().y();
  EXPECT_TRUE(stem.freeEnd[bottomFirst ? 0 : 1]);
  EXPECT_FALSE(stem.freeEnd[bottomFirst ? 1 : 0]);
}

TEST(Skeleton, NothingInNothingOut) {
  Mask empty(50, 40);
  thinToCentreLines(empty);
  EXPECT_TRUE(traceCentreLines(empty, 3).empty());
  Mask none;
  thinToCentreLines(none);
  EXPECT_TRUE(traceCentreLines(none, 3).empty());
}

}  // namespace
}  // namespace wp::seed
