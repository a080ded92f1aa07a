// Reading pictures for seeding: formats, colour to grey, transparency, and every kind of
// bad picture. Real files, written by OpenCV or by hand.
#include "io/picture.h"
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

// The reader's checks alone, before any pixel is decoded: the size, or decodePicture's
// refusal.
TEST(GreyImage, ReadsThePictureSizeWithoutDecoding) {
  int width = 0, height = 0;
  std::string error;
  ASSERT_TRUE(readPictureSize(encode(colourPicture(), ".png"), width, height, error)) << error;
  EXPECT_EQ(width, 60);
  EXPECT_EQ(height, 40);
  EXPECT_FALSE(readPictureSize("hello", width, height, error));
  EXPECT_NE(error.find("not an image"), std::string::npos) << error;
  EXPECT_EQ(width, 60);  // untouched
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

// Headers alone, of a few dozen bytes, for the formats test_util.h has none for.
std::string gifDeclaring(std::uint16_t width, std::uint16_t height) {
  std::string g = "GIF89a";
  for (const std::uint16_t v : {width, height}) {
    g += static_cast<char>(v & 0xFF);
    g += static_cast<char>(v >> 8);
  }
  return g + std::string("\0\0\0;", 4);
}

std::string psdDeclaring(std::uint32_t width, std::uint32_t height) {
  std::string p = "8BPS" + std::string("\0\1\0\0\0\0\0\0\0\3", 10);  // version 1, 3 channels
  for (const std::uint32_t v : {height, width})
    for (int i = 3; i >= 0; --i) p += static_cast<char>((v >> (8 * i)) & 0xFF);
  return p + std::string("\0\x08\0\3", 4) + std::string(14, '\0');  // 8 bits, RGB
}

// A picture file that says it is huge is refused from its header, in every format, before a
// pixel is decoded (docs/seeding.md, "Limits"); the message names the limit.
TEST(GreyImage, RefusesBombsOfEveryFormatFromTheHeader) {
  expectRefused(test::pngDeclaring(100000, 100000), "larger than the limit");
  expectRefused(test::pngDeclaring(16384, 16384), "larger than the limit");  // 268 MP
  expectRefused(test::jpegDeclaring(65535, 65535), "larger than the limit");
  expectRefused(gifDeclaring(65535, 65535), "larger than the limit");
  expectRefused(bmpHeader(100000, 100000), "larger than the limit");
  expectRefused(psdDeclaring(100000, 100000), "larger than the limit");
  expectRefused("P5\n100000 100000\n255\n", "larger than the limit");
}

std::string encodePng(const cv::Mat& m) {
  return encode(m, ".png");
}

void putBigEndian(std::string& b, std::size_t at, std::uint32_t v) {
  for (int i = 0; i < 4; ++i)
    b[at + static_cast<std::size_t>(i)] = static_cast<char>((v >> (8 * (3 - i))) & 0xFF);
}

// A small PNG whose data inflates to far more than its header says (stb_image would inflate
// all of it: a 2 MB file made 2 GB), and one whose chunk says it is longer than the file
// (stb_image would allocate that much first): both refused before stb_image reads them.
TEST(GreyImage, RefusesPngsThatHoldMoreThanTheirHeaderSays) {
  std::string bomb = encodePng(cv::Mat(4096, 4096, CV_8U, cv::Scalar(0)));  // 16 MB inflated
  ASSERT_LT(bomb.size(), 100'000u);
  putBigEndian(bomb, 16, 64);  // IHDR: 64x64
  putBigEndian(bomb, 20, 64);
  expectRefused(bomb, "decompression bomb");
  std::string longChunk = encodePng(cv::Mat(16, 16, CV_8U, cv::Scalar(90)));
  const std::size_t idat = longChunk.find("IDAT");
  ASSERT_NE(idat, std::string::npos);
  putBigEndian(longChunk, idat - 4, 0x7FFFFFF0);
  expectRefused(longChunk, "runs past the end");
  // Not a bomb: rows as the header says, interlaced or not, 16 bits or 8.
  GreyImage g;
  std::string error;
  EXPECT_TRUE(
      decodeGreyImage(encodePng(cv::Mat(300, 200, CV_16UC3, cv::Scalar(9, 9, 9))), g, error))
      << error;
}

// Empty IDAT chunks hold no data and a PNG may have them, first or between the others: it
// reads as the same picture without them (stb_image alone copied an empty first one into a
// buffer it did not have yet).
TEST(GreyImage, ReadsPngsWithEmptyDataChunks) {
  cv::Mat m(40, 30, CV_8U);
  cv::randu(m, 0, 255);
  const std::string png = encodePng(m);
  const std::size_t idat = png.find("IDAT") - 4;
  const std::string emptyIdat("\0\0\0\0IDAT\x35\xaf\x06\x1e", 12);  // with its CRC
  const std::string first = png.substr(0, idat) + emptyIdat + emptyIdat + png.substr(idat);
  GreyImage plain, withEmpty;
  std::string error;
  ASSERT_TRUE(decodeGreyImage(png, plain, error)) << error;
  ASSERT_TRUE(decodeGreyImage(first, withEmpty, error)) << error;
  EXPECT_EQ(withEmpty.width, plain.width);
  EXPECT_EQ(withEmpty.height, plain.height);
  EXPECT_EQ(withEmpty.pixels, plain.pixels);
}

// The JPEG damage that stb_image 2.27 would read past its tables for, or decode from memory
// it never set (so that one file decoded one time and not the next), and endless scans.
TEST(GreyImage, RefusesJpegsThatWouldMisleadTheDecoder) {
  std::string tooManyCodes("\xff\xd8\xff\xc4\x00\x13\x00", 7);  // SOI, DHT: DC table 0
  tooManyCodes += std::string(16, '\x20') + "\xff\xd9";         // 16 x 32 = 512 codes
  expectRefused(tooManyCodes, "more than 256 codes");

  cv::Mat m(64, 80, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::circle(m, {40, 32}, 20, cv::Scalar(0, 0, 255), 3);
  const std::string whole = encode(m, ".jpg");
  std::string noTables = whole;  // each Huffman table segment made an APP5 segment
  for (std::size_t at = 0; (at = noTables.find("\xff\xc4", at)) != std::string::npos;)
    noTables[at + 1] = '\xe5';
  expectRefused(noTables, "never defined");

  std::vector<uchar> buf;
  ASSERT_TRUE(cv::imencode(".jpg", m, buf, {cv::IMWRITE_JPEG_PROGRESSIVE, 1}));
  std::string progressive(buf.begin(), buf.end());
  GreyImage g;
  std::string error;
  ASSERT_TRUE(decodeGreyImage(progressive, g, error)) << error;  // about ten scans
  // Its first scan (every component's DC coefficients) made an APP5 segment: the scans
  // that refine them refine memory never set. Its first scan's range made 0 to 5: DC and AC.
  const std::size_t firstScan = progressive.find("\xff\xda");
  std::string unlaid = progressive;
  unlaid[firstScan + 1] = '\xe5';
  expectRefused(unlaid, "refines coefficients never laid");
  std::string mixed = progressive;
  mixed[firstScan + 6 + 2 * static_cast<unsigned char>(progressive[firstScan + 4])] = 5;
  expectRefused(mixed, "coefficients are out of order");
  const std::size_t lastScan = progressive.rfind("\xff\xda");
  const std::string scan = progressive.substr(lastScan, progressive.size() - 2 - lastScan);
  std::string endless = progressive.substr(0, progressive.size() - 2);
  for (int k = 0; k < 100; ++k) endless += scan;
  expectRefused(endless + "\xff\xd9", "more than 100 scans");
}

// A 16-bit PGM asked for as RGBA (as the renderer asks for an underlay): stb_image 2.27
// would convert it as if it were 8-bit and read past its pixels; converted here instead.
// (The samples' two bytes are alike: stb_image 2.27 reads them in the wrong order.)
TEST(GreyImage, ConvertsSixteenBitPnmsToTheChannelsAskedFor) {
  const std::string pgm =
      std::string("P5\n3 1\n65535\n") + std::string("\xff\xff\x80\x80\x00\x00", 6);
  for (const int channels : {0, 1, 2, 3, 4}) {
    SCOPED_TRACE(channels);
    Picture p;
    std::string error;
    ASSERT_TRUE(decodePicture(pgm, channels, p, error)) << error;
    const int n = channels == 0 ? 1 : channels;
    ASSERT_EQ(p.channels, n);
    ASSERT_EQ(p.pixels.size(), 3u * static_cast<std::size_t>(n));
    for (int c = 0; c < n; ++c) {
      const bool alpha = n == 2 || n == 4 ? c == n - 1 : false;
      EXPECT_EQ(p.pixels[static_cast<std::size_t>(c)], 255);
      EXPECT_EQ(p.pixels[static_cast<std::size_t>(n + c)], alpha ? 255 : 128);
      EXPECT_EQ(p.pixels[static_cast<std::size_t>(2 * n + c)], alpha ? 255 : 0);
    }
  }
}

// A PNM header's number longer than an int, which stb_image 2.27 would overflow reading,
// and a PNM shorter than its header says.
TEST(GreyImage, RefusesPnmsWithNumbersTooLongOrPixelsMissing) {
  expectRefused("P5\n# a comment\n48 5555555555555\n255\n", "too large");
  expectRefused("P6 2147483648 1 255\n", "too large");
  GreyImage g;
  std::string error;
  EXPECT_TRUE(decodeGreyImage(std::string("P5 2 1 255\n\x10\x20", 13), g, error)) << error;
  // Fewer pixels than the header says: stb_image would leave the rest as its memory was.
  expectRefused("P5 2 1 255\n\x10", "truncated");
  expectRefused("P6 # a comment\n4 4 65535\n" + std::string(95, '\x7f'), "truncated");
}

// stb_image puts an unknown PNG chunk's name, four bytes of the file, into its message: a
// newline or a terminal's escape there must not reach the message.
TEST(GreyImage, MessagesHoldNoBytesOfTheFileThatAreNotText) {
  std::string png = encodePng(cv::Mat(8, 8, CV_8U, cv::Scalar(0)));
  const std::size_t idat = png.find("IDAT");
  png.replace(idat, 4, "\n\x1b[A");  // a critical chunk of that name
  GreyImage g;
  std::string error;
  ASSERT_FALSE(decodeGreyImage(png, g, error));
  EXPECT_NE(error.find("PNG chunk not known"), std::string::npos) << error;
  for (const char c : error) EXPECT_TRUE(c >= ' ' && c <= '~') << error;
}

}  // namespace
}  // namespace wp
