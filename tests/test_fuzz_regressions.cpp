// Replays the fuzzer's seed corpus and every input that once crashed it
// (tests/fuzz/regressions/) through the readers, checking the fuzzer's properties.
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
      if (entry.path().filename() == ".keep") continue;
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

}  // namespace
}  // namespace wp
