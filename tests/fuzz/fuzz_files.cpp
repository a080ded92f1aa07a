// libFuzzer target for everything that reads a file a user may hand us: painting files and
// brush scripts. Beyond "no crash", it checks a property: whatever parses, when written
// and read again, reads back to the same text. Built by scripts/test with clang
// (-DWATERPAINT_FUZZ=ON) and run for a bounded time; crashes become files in
// tests/fuzz/regressions/, which test_fuzz_regressions.cpp replays in every build.
#include "io/brush_script.h"
#include "io/painting_file.h"

#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  std::string error;
  wp::Document document;
  if (wp::parseDocument(text, document, error)) {
    const std::string once = wp::serializeDocument(document);
    wp::Document again;
    if (!wp::parseDocument(once, again, error) || wp::serializeDocument(again) != once) {
      std::abort();  // what we write must read back as the same painting
    }
  } else if (error.empty()) {
    std::abort();  // a refusal must say why
  }
  wp::BrushScript script;
  if (!wp::parseBrushScript(text, script, error) && error.empty()) std::abort();
  return 0;
}
