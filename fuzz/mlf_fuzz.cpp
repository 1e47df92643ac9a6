// Fuzz target: master label files: the pattern table, then every entry's
// labels.
#include "fuzz/fuzz_input.h"
#include "htkio/labels/label.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = ghtk::fuzz::temp_file_with(ghtk::fuzz::text_of(data, size));
  ghtk::fuzz::expect_only_htk_errors([&] {
    ghtk::LabelStore store;
    store.add_mlf(path);
    for (const std::string& p : store.entry_patterns(0))
      ghtk::fuzz::expect_only_htk_errors([&] { store.load(p); });
  });
  return 0;
}
