// Reading pictures for seeding: formats, colour to grey, transparency, and every kind of
// bad picture (issue 6, items 1 and 8). Real files, written by OpenCV or by hand.
#include "seed/grey_image.h"
#include "test_util.h"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace wp {
namespace {

using test::TempDir;

std::string encode(const cv::Mat& m, const char* ext) {
  std::vector<uchar> buf;
  EXPECT_TRUE(cv::imencode(ext, m, buf));
  return std::string(buf.begin(), buf.end());
}

// A colour picture: white, with a pure red, green and blue square.
cv::Mat colourPicture() {
  cv::Mat m(40, 60, CV_8UC3, cv::Scalar(255, 255, 255));
  m(cv::Rect(0, 0, 20, 20)).setTo(cv::Scalar(0, 0, 255));   // red (OpenCV is BGR)
  m(cv::Rect(20, 0, 20, 20)).setTo(cv::Scalar(0, 255, 0));  // green
  m(cv::Rect(40, 0, 20, 20)).setTo(cv::Scalar(255, 0, 0));  // blue
  return m;
}

TEST(GreyImage, ReadsPngJpegAndBmpAsGrey) {
  for (const char* ext : {".png", ".bmp", ".jpg"}) {
    SCOPED_TRACE(ext);
    GreyImage g;
    std::string error;
    ASSERT_TRUE(decodeGreyImage(encode(colourPicture(), ext), g, error)) << error;
    EXPECT_EQ(g.width, 60);
    EXPECT_EQ(g.height, 40);
    const int slack = std::string(ext) == ".jpg" ? 6 : 0;  // JPEG is lossy
    EXPECT_NEAR(g.at(10, 10), 76, slack);                  // Rec. 601: 0.299 * 255
    EXPECT_NEAR(g.at(30, 10), 150, slack);                 // 0.587 * 255
    EXPECT_NEAR(g.at(50, 10), 29, slack);                  // 0.114 * 255
    EXPECT_NEAR(g.at(30, 30), 255, slack);
  }
}

TEST(GreyImage, ReadsGreyAndSixteenBitPngs) {
  cv::Mat grey(10, 12, CV_8U, cv::Scalar(200));
  grey.at<std::uint8_t>(3, 4) = 7;
  GreyImage g;
  std::string error;
  ASSERT_TRUE(decodeGreyImage(encode(grey, ".png"), g, error)) << error;
  EXPECT_EQ(g.at(4, 3), 7);
  EXPECT_EQ(g.at(0, 0), 200);
  cv::Mat deep(10, 12, CV_16U, cv::Scalar(65535));
  ASSERT_TRUE(decodeGreyImage(encode(deep, ".png"), g, error)) << error;
  EXPECT_EQ(g.at(5, 5), 255);
}

TEST(GreyImage, TransparentPartsAreWhitePaper) {
  cv::Mat m(10, 10, CV_8UC4, cv::Scalar(0, 0, 0, 0));        // black, fully transparent
  m(cv::Rect(0, 0, 5, 10)).setTo(cv::Scalar(0, 0, 0, 255));  // black ink, opaque
  GreyImage g;
  std::string error;
  ASSERT_TRUE(decodeGreyImage(encode(m, ".png"), g, error)) << error;
  EXPECT_EQ(g.at(2, 5), 0);
  EXPECT_EQ(g.at(8, 5), 255);
}

TEST(GreyImage, LoadsFilesAndNamesThemInMessages) {
  TempDir dir;
  ASSERT_TRUE(cv::imwrite(dir.file("a.png"), colourPicture()));
  GreyImage g;
  std::string error;
  ASSERT_TRUE(loadGreyImage(dir.file("a.png"), g, error)) << error;
  EXPECT_EQ(g.width, 60);
  EXPECT_FALSE(loadGreyImage(dir.file("missing.png"), g, error));
  EXPECT_NE(error.find("missing.png"), std::string::npos) << error;
  test::writeText(dir.file("notes.png"), "just some words, not a picture");
  EXPECT_FALSE(loadGreyImage(dir.file("notes.png"), g, error));
  EXPECT_NE(error.find("notes.png: not an image"), std::string::npos) << error;
}

void expectRefused(const std::string& bytes, const std::string& words) {
  GreyImage g;
  g.width = 3;  // untouched on failure
  std::string error;
  EXPECT_FALSE(decodeGreyImage(bytes, g, error));
  EXPECT_NE(error.find(words), std::string::npos) << error;
  EXPECT_EQ(g.width, 3);
  EXPECT_TRUE(g.pixels.empty());
}

TEST(GreyImage, RefusesWhatIsNotAnImage) {
  expectRefused("", "empty");
  expectRefused("hello", "not an image");
  expectRefused(std::string("\x89PNG\r\n\x1a\n", 8), "not an image");
}

TEST(GreyImage, RefusesTruncatedImages) {
  cv::Mat m(120, 160, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::circle(m, {80, 60}, 40, cv::Scalar(0, 0, 255), 5);
  for (const char* ext : {".png", ".jpg", ".bmp"}) {
    SCOPED_TRACE(ext);
    const std::string whole = encode(m, ext);
    for (const double part : {0.95, 0.5, 0.1}) {
      expectRefused(
          whole.substr(0, static_cast<std::size_t>(static_cast<double>(whole.size()) * part)), "");
    }
  }
}

// A BMP header alone, claiming any size: enough for the size check, which must come first.
std::string bmpHeader(std::int32_t width, std::int32_t height) {
  std::string b(54, '\0');
  auto put = [&](std::size_t at, std::uint32_t v, int bytes) {
    for (int i = 0; i < bytes; ++i)
      b[at + static_cast<std::size_t>(i)] = static_cast<char>((v >> (8 * i)) & 0xFF);
  };
  b[0] = 'B';
  b[1] = 'M';
  put(2, 54, 4);
  put(10, 54, 4);  // pixels start right after the header
  put(14, 40, 4);
  put(18, static_cast<std::uint32_t>(width), 4);
  put(22, static_cast<std::uint32_t>(height), 4);
  put(26, 1, 2);
  put(28, 24, 2);
  return b;
}

TEST(GreyImage, RefusesEmptyAndOversizedImagesFromTheHeader) {
  expectRefused(bmpHeader(0, 0), "");
  expectRefused(bmpHeader(20000, 100), "larger than the limit");
  expectRefused(bmpHeader(12000, 12000), "larger than the limit");  // sides fit, 144 MP do not
  // Within the limits but without its pixels: truncated.
  expectRefused(bmpHeader(100, 100), "truncated");
}

}  // namespace
}  // namespace wp
