// Fuzz target: pronunciation dictionaries, read and written again.
#include "fuzz/fuzz_input.h"
#include "htkio/dict/dict.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  ghtk::fuzz::expect_only_htk_errors(
      [&] { ghtk::Dictionary::parse(ghtk::fuzz::text_of(data, size), "fuzz.dict").format(); });
  return 0;
}
