// libFuzzer target for the pictures a user may hand us (a scan, a download, a photo dropped
// on the window) and the whole seeding pipeline behind them: the first bytes of an input are
// the seeding options, the rest a picture file (picture_checks.h says how). Beyond "no
// crash", it checks what each step promises (picture_checks.h, which test_fuzz_regressions.cpp
// runs on the stored inputs too). Built by scripts/test with clang (-DWATERPAINT_FUZZ=ON) and
// run for a bounded time, with the seed corpus tests/fuzz/pictures/ and the dictionary
// tests/fuzz/pictures.dict (docs/fuzzing.md); crashes become files in
// tests/fuzz/regressions/pictures/.
#include "picture_checks.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string why =
      wp::fuzz::checkPictureInput(std::string_view(reinterpret_cast<const char*>(data), size));
  if (!why.empty()) {
    std::fprintf(stderr, "fuzz_pictures: %s\n", why.c_str());
    std::abort();
  }
  return 0;
}
