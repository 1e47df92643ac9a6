// Fuzz target: configuration files (HTK's "[MODULE:] NAME = value" lines,
// #include of files that do not exist, typed values) and their listing.
#include "fuzz/fuzz_input.h"
#include "htkio/base/config.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  ghtk::fuzz::expect_only_htk_errors([&] {
    ghtk::Config c;
    c.load_text(ghtk::fuzz::text_of(data, size), "fuzz.cfg");
    c.print();
  });
  return 0;
}
