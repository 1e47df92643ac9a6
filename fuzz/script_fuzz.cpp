// Fuzz target: script files (-S): words with HTK's quoting.
#include "fuzz/fuzz_input.h"
#include "htkio/base/cmdline.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = ghtk::fuzz::temp_file_with(ghtk::fuzz::text_of(data, size));
  ghtk::fuzz::expect_only_htk_errors([&] { ghtk::read_script_file(path); });
  return 0;
}
