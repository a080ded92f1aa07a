// Replays the fuzzers' seed corpora and every input that once crashed them through the
// readers, checking the fuzzers' properties: painting files and brush scripts (fuzz_files:
// tests/fuzz/corpus/, tests/fuzz/regressions/), pictures and seeding (fuzz_pictures:
// tests/fuzz/pictures/, tests/fuzz/regressions/pictures/, checked by the target's own
// fuzz/picture_checks.h).
#include "fuzz/picture_checks.h"
#include "io/brush_script.h"
#include "io/painting_file.h"
#include "test_util.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace wp {
namespace {

TEST(FuzzRegressions, EveryStoredInputIsHandled) {
  std::size_t replayed = 0;
  for (const char* folder : {"corpus", "regressions"}) {
    const std::filesystem::path dir = std::filesystem::path(WATERPAINT_TESTS) / "fuzz" / folder;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
      if (!entry.is_regular_file() || entry.path().filename() == ".keep") continue;
      const std::string text = test::readText(entry.path().string());
      Document d;
      std::string error;
      if (parseDocument(text, d, error)) {
        const std::string once = serializeDocument(d);
        Document again;
        ASSERT_TRUE(parseDocument(once, again, error)) << entry.path() << ": " << error;
        EXPECT_EQ(serializeDocument(again), once) << entry.path();
      } else {
        EXPECT_FALSE(error.empty()) << entry.path();
      }
      BrushScript s;
      if (!parseBrushScript(text, s, error)) {
        EXPECT_FALSE(error.empty()) << entry.path();
      }
      ++replayed;
    }
  }
  EXPECT_GE(replayed, 2u);
}

TEST(FuzzRegressions, EveryStoredPictureKeepsThePromises) {
  std::size_t replayed = 0;
  const std::filesystem::path root = std::filesystem::path(WATERPAINT_TESTS) / "fuzz";
  for (const std::filesystem::path& dir : {root / "pictures", root / "regressions" / "pictures"}) {
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
      if (!entry.is_regular_file() || entry.path().extension() != ".case") continue;
      const std::string input = test::readText(entry.path().string());
      EXPECT_EQ(fuzz::checkPictureInput(input), "") << entry.path();
      ++replayed;
      // The corpus's pictures are real ones, in every format the reader takes: all but the
      // bombs, the truncated one and the one in a format it does not take decode.
      const std::string name = entry.path().filename().string();
      if (dir == root / "pictures" && !name.starts_with("bomb") && !name.starts_with("truncated") &&
          !name.starts_with("unsupported")) {
        GreyImage g;
        std::string error;
        EXPECT_TRUE(decodeGreyImage(fuzz::readPictureCase(input).picture, g, error))
            << entry.path() << ": " << error;
      }
    }
  }
  EXPECT_GE(replayed, 25u);
}

}  // namespace
}  // namespace wp
