#include "video/video_writer.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <stdlib.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <iterator>
#include <random>
#include <set>
#include <string>
#include <vector>

namespace wp {
namespace {

namespace fs = std::filesystem;

using Pixels = std::vector<std::uint8_t>;

// A gradient with a square crossing it: every frame differs, as a time-lapse's do.
Pixels movingPicture(int width, int height, int frame) {
  Pixels rgba(static_cast<std::size_t>(width) * height * 4);
  const int side = height / 4;
  const int left = (frame * 5) % (width - side);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      std::uint8_t* p = &rgba[(static_cast<std::size_t>(y) * width + x) * 4];
      const bool square = x >= left && x < left + side && y >= side && y < 2 * side;
      p[0] = square ? 240 : static_cast<std::uint8_t>(x * 255 / width);
      p[1] = square ? 40 : static_cast<std::uint8_t>(y * 255 / height);
      p[2] = square ? 30 : 160;
      p[3] = 255;
    }
  }
  return rgba;
}

// Opens `writer` at `path` (64x48, 30 fps) and hands it `frames` frames of movingPicture.
void startVideo(VideoWriter& writer, const fs::path& path, int frames) {
  std::string error;
  ASSERT_TRUE(writer.open(path.string(), 64, 48, 30, error)) << error;
  for (int i = 0; i < frames; ++i)
    ASSERT_TRUE(writer.addFrame(movingPicture(64, 48, i).data(), error)) << error;
}

// Random pixels, which no encoder can make small.
Pixels noise(int width, int height, std::mt19937& random) {
  Pixels rgba(static_cast<std::size_t>(width) * height * 4);
  for (std::uint8_t& byte : rgba) byte = static_cast<std::uint8_t>(random() & 0xff);
  return rgba;
}

std::string readAll(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void writeAll(const fs::path& path, const std::string& contents) {
  std::ofstream(path, std::ios::binary) << contents;
}

std::set<std::string> entriesOf(const fs::path& folder) {
  std::set<std::string> names;
  for (const fs::directory_entry& entry : fs::directory_iterator(folder))
    names.insert(entry.path().filename().string());
  return names;
}

// Everything a shell command line writes to its stdout, bytes as they come.
std::string commandOutput(const std::string& command) {
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return "popen failed";
  std::string output;
  char buffer[65536];
  std::size_t got = 0;
  while ((got = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) output.append(buffer, got);
  ::pclose(pipe);
  return output;
}

// What ffprobe says of the file's first video stream, "key=value" lines.
std::string probe(const fs::path& path) {
  return commandOutput(
      "ffprobe -v error -select_streams v:0 -count_frames -show_entries "
      "stream=codec_name,width,height,nb_read_frames,pix_fmt,r_frame_rate -of default=nw=1 '" +
      path.string() + "' 2>&1");
}

// Each of `lines` ("width=320") is a line of what ffprobe says of the file.
void expectProbed(const fs::path& path, std::initializer_list<const char*> lines) {
  const std::string info = probe(path);
  for (const char* line : lines) {
    EXPECT_NE(info.find(std::string(line) + "\n"), std::string::npos) << line << " in\n" << info;
  }
}

// The MD5 of every frame decoded to RGB: equal for two videos that show the same pictures.
std::string decodedMd5(const fs::path& path) {
  return commandOutput("ffmpeg -v error -i '" + path.string() +
                       "' -f rawvideo -pix_fmt rgb24 -f md5 - 2>&1");
}

// An animated WebP, read from its RIFF chunks (FFmpeg 5.1 cannot decode animated WebP).
struct WebPAnimation {
  bool valid = false;
  int width = 0;
  int height = 0;
  int loops = -1;  // 0: forever
  int frames = 0;  // ANMF chunks
};

std::uint32_t littleEndian(const std::string& bytes, std::size_t at, int count) {
  std::uint32_t value = 0;
  for (int i = count - 1; i >= 0; --i)
    value = (value << 8) | static_cast<std::uint8_t>(bytes[at + static_cast<std::size_t>(i)]);
  return value;
}

WebPAnimation readWebP(const std::string& file) {
  WebPAnimation animation;
  if (file.size() < 12 || file.compare(0, 4, "RIFF") != 0 || file.compare(8, 4, "WEBP") != 0)
    return animation;
  std::size_t at = 12;
  while (at + 8 <= file.size()) {
    const std::string kind = file.substr(at, 4);
    const std::uint32_t size = littleEndian(file, at + 4, 4);
    const std::size_t body = at + 8;
    if (body + size > file.size()) return animation;
    if (kind == "VP8X" && size >= 10) {
      animation.width = static_cast<int>(littleEndian(file, body + 4, 3)) + 1;
      animation.height = static_cast<int>(littleEndian(file, body + 7, 3)) + 1;
    }
    if (kind == "ANIM" && size >= 6)
      animation.loops = static_cast<int>(littleEndian(file, body + 4, 2));
    if (kind == "ANMF") ++animation.frames;
    at = body + size + (size & 1);  // chunks are padded to an even size
  }
  animation.valid = at == file.size();
  return animation;
}

class VideoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "waterpaint-video-XXXXXX").string();
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
    folder_ = pattern;
  }
  void TearDown() override { fs::remove_all(folder_); }

  // Writes `frames` frames of the moving picture; false with the reason on failure.
  static bool writeVideo(const fs::path& path, int width, int height, double fps, int frames,
                         std::string& error) {
    VideoWriter writer;
    if (!writer.open(path.string(), width, height, fps, error)) return false;
    for (int i = 0; i < frames; ++i)
      if (!writer.addFrame(movingPicture(width, height, i).data(), error)) return false;
    return writer.finish(error);
  }

  fs::path folder_;
};

TEST(VideoFormat, IsTakenFromTheExtension) {
  EXPECT_EQ(videoFormatOf("a/time-lapse.mp4"), VideoFormat::Mp4);
  EXPECT_EQ(videoFormatOf("LAPSE.MP4"), VideoFormat::Mp4);
  EXPECT_EQ(videoFormatOf("x.WebP"), VideoFormat::WebP);
  EXPECT_EQ(videoFormatOf("x.gif"), VideoFormat::Gif);
  EXPECT_EQ(videoFormatOf("x.png"), std::nullopt);
  EXPECT_EQ(videoFormatOf("mp4"), std::nullopt);
  EXPECT_EQ(videoFormatOf("folder.mp4/lapse"), std::nullopt);
  EXPECT_EQ(videoFormatOf("x.mp4.tmp"), std::nullopt);
  EXPECT_STREQ(videoFormatName(VideoFormat::Mp4), "MP4");
  EXPECT_STREQ(videoFormatName(VideoFormat::WebP), "WebP");
  EXPECT_STREQ(videoFormatName(VideoFormat::Gif), "GIF");
}

TEST_F(VideoTest, Mp4IsH264WithEveryFrame) {
  const fs::path path = folder_ / "lapse.mp4";
  std::string error;
  ASSERT_TRUE(writeVideo(path, 320, 200, 24, 48, error)) << error;
  expectProbed(path, {"codec_name=h264", "width=320", "height=200", "pix_fmt=yuv420p",
                      "r_frame_rate=24/1", "nb_read_frames=48"});
  EXPECT_EQ(entriesOf(folder_), std::set<std::string>{"lapse.mp4"});
}

TEST_F(VideoTest, WebPIsAnEndlessAnimationOfEveryFrame) {
  const fs::path path = folder_ / "lapse.webp";
  std::string error;
  ASSERT_TRUE(writeVideo(path, 160, 100, 12, 20, error)) << error;
  const WebPAnimation animation = readWebP(readAll(path));
  EXPECT_TRUE(animation.valid);
  EXPECT_EQ(animation.width, 160);
  EXPECT_EQ(animation.height, 100);
  EXPECT_EQ(animation.loops, 0);
  EXPECT_EQ(animation.frames, 20);
  EXPECT_EQ(entriesOf(folder_), std::set<std::string>{"lapse.webp"});
}

TEST_F(VideoTest, GifHasEveryFrame) {
  const fs::path path = folder_ / "lapse.gif";
  std::string error;
  ASSERT_TRUE(writeVideo(path, 160, 100, 10, 20, error)) << error;
  expectProbed(path, {"codec_name=gif", "width=160", "height=100", "nb_read_frames=20"});
  // NETSCAPE2.0 is the application extension that makes a GIF loop.
  EXPECT_NE(readAll(path).find("NETSCAPE2.0"), std::string::npos);
}

// The time-lapse reads GL's pixels (bottom row first) straight into the writer's buffer; the
// video is the same as from top-down rows handed over with a copy. The copy is taken at
// once: the caller may draw the next frame into its pixels while the thread encodes.
TEST_F(VideoTest, FramesGivenBottomUpInTheWritersBufferMakeTheSameVideo) {
  const int width = 160, height = 100, frames = 12;
  for (const char* extension : {".mp4", ".gif", ".webp"}) {
    SCOPED_TRACE(extension);
    const fs::path copied = folder_ / (std::string("copied") + extension);
    const fs::path direct = folder_ / (std::string("direct") + extension);
    std::string error;
    VideoWriter a, b;
    ASSERT_TRUE(a.open(copied.string(), width, height, 10, error)) << error;
    ASSERT_TRUE(b.open(direct.string(), width, height, 10, error)) << error;
    Pixels reused;
    const std::size_t row = static_cast<std::size_t>(width) * 4;
    for (int i = 0; i < frames; ++i) {
      reused = movingPicture(width, height, i);
      ASSERT_TRUE(a.addFrame(reused.data(), error)) << error;
      std::uint8_t* buffer = b.frameBuffer(error);
      ASSERT_NE(buffer, nullptr) << error;
      EXPECT_EQ(b.frameBuffer(error), buffer) << "the same buffer until it is handed over";
      for (int y = 0; y < height; ++y)
        std::memcpy(buffer + static_cast<std::size_t>(height - 1 - y) * row,
                    reused.data() + static_cast<std::size_t>(y) * row, row);
      ASSERT_TRUE(b.addFrame(RowOrder::BottomUp, error)) << error;
      EXPECT_EQ(b.frames(), i + 1);
    }
    ASSERT_TRUE(a.finish(error)) << error;
    ASSERT_TRUE(b.finish(error)) << error;
    if (std::string(extension) == ".webp") {  // FFmpeg 5.1 cannot decode animated WebP
      EXPECT_TRUE(readAll(copied) == readAll(direct)) << "the two WebP files differ";
      continue;
    }
    const std::string md5 = decodedMd5(copied);
    EXPECT_NE(md5.find("MD5="), std::string::npos) << md5;
    EXPECT_EQ(md5, decodedMd5(direct));
    EXPECT_NE(probe(direct).find("nb_read_frames=" + std::to_string(frames) + "\n"),
              std::string::npos);
  }
}

// Frames are handed over faster than they are encoded, so addFrame waits for a buffer; every
// frame arrives, once and in order. Frame i is a flat grey of 20 + 3i, read back from the
// decoded video at the centre.
TEST_F(VideoTest, FramesHandedOverFasterThanEncodedAllArriveInOrder) {
  const int width = 320, height = 200, frames = 64;
  const fs::path path = folder_ / "greys.mp4";
  std::string error;
  VideoWriter writer;
  ASSERT_TRUE(writer.open(path.string(), width, height, 30, error)) << error;
  for (int i = 0; i < frames; ++i) {
    Pixels grey(static_cast<std::size_t>(width) * height * 4,
                static_cast<std::uint8_t>(20 + 3 * i));
    ASSERT_TRUE(writer.addFrame(grey.data(), error)) << error;
  }
  ASSERT_TRUE(writer.finish(error)) << error;
  const std::string decoded = commandOutput("ffmpeg -v error -i '" + path.string() +
                                            "' -f rawvideo -pix_fmt gray - 2>/dev/null");
  const std::size_t frameBytes = static_cast<std::size_t>(width) * height;
  ASSERT_EQ(decoded.size(), frameBytes * frames);
  for (int i = 0; i < frames; ++i) {
    const int centre = static_cast<std::uint8_t>(
        decoded[static_cast<std::size_t>(i) * frameBytes + frameBytes / 2 + width / 2]);
    EXPECT_NEAR(centre, 20 + 3 * i, 1) << "frame " << i;
  }
}

TEST_F(VideoTest, OpenRefusesWhatWillNotDoAndCreatesNothing) {
  writeAll(folder_ / "plain-file", "not a folder");
  fs::create_directory(folder_ / "taken.mp4");
  struct Case {
    std::string name;
    int width, height;
    double fps;
    std::string says;
  };
  const Case cases[] = {
      {"lapse.avi", 320, 200, 30, ".mp4, .webp or .gif"},
      {"lapse", 320, 200, 30, ".mp4, .webp or .gif"},
      {"lapse.mp4", 321, 200, 30, "even"},
      {"lapse.mp4", 320, 201, 30, "even"},
      {"lapse.gif", 321, 201, 30, ""},  // odd sides are fine outside MP4
      {"lapse.mp4", 0, 200, 30, "out of range"},
      {"lapse.webp", 320, -4, 30, "out of range"},
      {"lapse.gif", kMaxVideoSide + 1, 200, 30, "out of range"},
      {"lapse.mp4", 320, 200, 0, "frames a second"},
      {"lapse.mp4", 320, 200, 241, "frames a second"},
      {"lapse.mp4", 320, 200, std::nan(""), "frames a second"},
      {"lapse.gif", 320, 200, 60, "for a GIF"},
      {"missing/lapse.mp4", 320, 200, 30, "does not exist"},
      {"plain-file/lapse.mp4", 320, 200, 30, "is not a folder"},
      {"taken.mp4", 320, 200, 30, "is a folder"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name + " " + std::to_string(c.width) + "x" + std::to_string(c.height));
    VideoWriter writer;
    std::string error;
    const bool opened = writer.open((folder_ / c.name).string(), c.width, c.height, c.fps, error);
    if (c.says.empty()) {
      EXPECT_TRUE(opened) << error;
      writer.cancel();
    } else {
      EXPECT_FALSE(opened);
      EXPECT_FALSE(writer.isOpen());
      EXPECT_NE(error.find(c.says), std::string::npos) << error;
      EXPECT_NE(error.find(c.name), std::string::npos) << error;
    }
    EXPECT_EQ(entriesOf(folder_), (std::set<std::string>{"plain-file", "taken.mp4"}));
  }
}

TEST_F(VideoTest, CallsOutOfOrderAreRefused) {
  VideoWriter writer;
  std::string error;
  EXPECT_FALSE(writer.addFrame(movingPicture(64, 64, 0).data(), error));
  EXPECT_NE(error.find("no video"), std::string::npos) << error;
  EXPECT_FALSE(writer.finish(error));
  ASSERT_TRUE(writer.open((folder_ / "a.mp4").string(), 64, 64, 30, error)) << error;
  EXPECT_FALSE(writer.open((folder_ / "b.mp4").string(), 64, 64, 30, error));
  EXPECT_NE(error.find("already"), std::string::npos) << error;
  // A video without frames is no video.
  EXPECT_FALSE(writer.finish(error));
  EXPECT_NE(error.find("no frames"), std::string::npos) << error;
  EXPECT_TRUE(entriesOf(folder_).empty());
}

TEST_F(VideoTest, WhileWritingOnlyAHiddenPartialFileExists) {
  VideoWriter writer;
  std::string error;
  ASSERT_TRUE(writer.open((folder_ / "lapse.mp4").string(), 64, 64, 30, error)) << error;
  ASSERT_TRUE(writer.addFrame(movingPicture(64, 64, 0).data(), error)) << error;
  EXPECT_EQ(writer.frames(), 1);
  const std::set<std::string> names = entriesOf(folder_);
  ASSERT_EQ(names.size(), 1u);
  EXPECT_EQ(names.begin()->rfind(".lapse.mp4.tmp-", 0), 0u) << *names.begin();
}

TEST_F(VideoTest, CancelLeavesNothingAndKeepsTheOldFile) {
  const std::string old = "an earlier time-lapse, byte for byte";
  writeAll(folder_ / "kept.gif", old);
  for (const char* name : {"lapse.mp4", "lapse.webp", "lapse.gif", "kept.gif"}) {
    SCOPED_TRACE(name);
    VideoWriter writer;
    ASSERT_NO_FATAL_FAILURE(startVideo(writer, folder_ / name, 5));
    writer.cancel();
    EXPECT_FALSE(writer.isOpen());
    EXPECT_EQ(writer.frames(), 0);
    EXPECT_EQ(entriesOf(folder_), std::set<std::string>{"kept.gif"});
  }
  EXPECT_EQ(readAll(folder_ / "kept.gif"), old);
}

TEST_F(VideoTest, DestroyingAnUnfinishedWriterLeavesNothing) {
  for (const char* name : {"lapse.mp4", "lapse.webp", "lapse.gif"}) {
    SCOPED_TRACE(name);
    {
      VideoWriter writer;
      ASSERT_NO_FATAL_FAILURE(startVideo(writer, folder_ / name, 5));
    }
    EXPECT_TRUE(entriesOf(folder_).empty());
  }
}

TEST_F(VideoTest, AnExistingFileIsReplacedOnlyOnSuccess) {
  const fs::path path = folder_ / "lapse.mp4";
  writeAll(path, "the old video");
  {
    VideoWriter writer;
    std::string error;
    ASSERT_TRUE(writer.open(path.string(), 64, 48, 30, error)) << error;
    EXPECT_EQ(readAll(path), "the old video");  // untouched while the new one is written
    for (int i = 0; i < 10; ++i)
      ASSERT_TRUE(writer.addFrame(movingPicture(64, 48, i).data(), error));
    ASSERT_TRUE(writer.finish(error)) << error;
  }
  EXPECT_NE(probe(path).find("nb_read_frames=10\n"), std::string::npos) << probe(path);
  EXPECT_EQ(entriesOf(folder_), std::set<std::string>{"lapse.mp4"});
  // Written as an ordinary document, not mkstemp's owner-only 0600.
  EXPECT_EQ(fs::status(path).permissions() & fs::perms::others_read, fs::perms::others_read);
}

TEST_F(VideoTest, FinishFailsWhenTheFolderHasGone) {
  const fs::path inner = folder_ / "inner";
  fs::create_directory(inner);
  VideoWriter writer;
  std::string error;
  ASSERT_TRUE(writer.open((inner / "lapse.mp4").string(), 64, 48, 30, error)) << error;
  ASSERT_TRUE(writer.addFrame(movingPicture(64, 48, 0).data(), error)) << error;
  // Linux lets the open temporary file be written on after this; only the rename fails.
  fs::remove_all(inner);
  EXPECT_FALSE(writer.finish(error));
  EXPECT_NE(error.find("lapse.mp4"), std::string::npos) << error;
  EXPECT_FALSE(writer.isOpen());
  EXPECT_TRUE(entriesOf(folder_).empty());
}

// A disk that fills up mid-export, made by a file size limit in a child process (the limit
// would break the rest of the test run): the export must fail, with the reason, and leave
// the folder as it was.
class VideoFullDiskTest : public VideoTest, public ::testing::WithParamInterface<const char*> {
 protected:
  // The export in the child: 0 failed as it should, 2 open failed, 3 the export
  // succeeded, 4 failed without naming the file (and 1 is a sanitizer's report).
  static int exportNoise(const fs::path& path) {
    ::signal(SIGXFSZ, SIG_IGN);  // a write past the limit then fails with EFBIG
    const rlimit limit{32 * 1024, 32 * 1024};
    ::setrlimit(RLIMIT_FSIZE, &limit);
    std::mt19937 random(7);
    VideoWriter writer;
    std::string error;
    if (!writer.open(path.string(), 320, 200, 30, error)) return 2;
    std::string where = "finish";
    for (int i = 0; i < 60; ++i) {
      if (!writer.addFrame(noise(320, 200, random).data(), error)) {
        where = "frame " + std::to_string(i);
        break;
      }
    }
    if (where == "finish" && writer.finish(error)) return 3;
    std::fprintf(stderr, "the child's export failed at %s, as it should: %s\n", where.c_str(),
                 error.c_str());
    return error.find(path.string()) == std::string::npos ? 4 : 0;
  }

  // Runs exportNoise in a child and gives its exit code. The child leaves by exit(), not
  // _exit(), so that LeakSanitizer also checks these failure paths.
  static int exportUnderALimit(const fs::path& path) {
    std::fflush(nullptr);  // or the child would write the parent's buffered output again
    const pid_t child = ::fork();
    if (child == 0) std::exit(exportNoise(path));
    int status = 0;
    ::waitpid(child, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : 100 + WTERMSIG(status);
  }
};

TEST_P(VideoFullDiskTest, LeavesNothing) {
  EXPECT_EQ(exportUnderALimit(folder_ / (std::string("lapse") + GetParam())), 0);
  EXPECT_TRUE(entriesOf(folder_).empty());
}

TEST_P(VideoFullDiskTest, LeavesTheOldFileAsItWas) {
  const fs::path path = folder_ / (std::string("lapse") + GetParam());
  const std::string old = "the previous export";
  writeAll(path, old);
  EXPECT_EQ(exportUnderALimit(path), 0);
  EXPECT_EQ(entriesOf(folder_), std::set<std::string>{path.filename().string()});
  EXPECT_EQ(readAll(path), old);
}

INSTANTIATE_TEST_SUITE_P(Formats, VideoFullDiskTest, ::testing::Values(".mp4", ".webp", ".gif"),
                         [](const ::testing::TestParamInfo<const char*>& param) {
                           return std::string(param.param + 1);
                         });

}  // namespace
}  // namespace wp
