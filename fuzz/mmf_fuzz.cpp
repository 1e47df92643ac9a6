// Fuzz target: MMFs, text or binary (natural byte order when the input's
// length is odd), every model they define, checked and written again.
#include "fuzz/fuzz_input.h"
#include "hmmdefs/mmf/mmf.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  ghtk::MmfConfig cfg;
  cfg.natural_read_order = size & 1;
  const std::string path = ghtk::fuzz::temp_file_with(ghtk::fuzz::text_of(data, size));
  ghtk::fuzz::expect_only_htk_errors([&] {
    ghtk::HmmSet hs = ghtk::load_hmm_set({path}, "", cfg);
    ghtk::format_mmf(hs, 1, size & 2, cfg);
  });
  return 0;
}
