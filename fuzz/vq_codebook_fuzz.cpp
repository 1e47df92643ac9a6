// Fuzz target: VQ codebook files (HVQ's LoadVQTab text), read and written
// back.
#include "fuzz/fuzz_input.h"
#include "htkio/vq/vq_codebook_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  ghtk::fuzz::expect_only_htk_errors([&] {
    const ghtk::VqCodebook cb = ghtk::parse_vq_codebook(ghtk::fuzz::text_of(data, size), "fuzz.cb", 0);
    ghtk::format_vq_codebook(cb);
  });
  return 0;
}
