// Fuzz target: HMM lists ("logical [physical]" lines in HTK quoting).
#include "fuzz/fuzz_input.h"
#include "hmmdefs/mmf/hmmlist.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  ghtk::fuzz::expect_only_htk_errors(
      [&] { ghtk::parse_hmm_list(ghtk::fuzz::text_of(data, size), "fuzz.lst"); });
  return 0;
}
