// Fuzz target: HHEd edit scripts (commands and item lists) on a small
// model set. Commands that write files (CO) write into a private directory.
#include <unistd.h>

#include <cstdlib>
#include <string>

#include "fuzz/fuzz_input.h"
#include "fuzz/fuzz_models.h"
#include "hmmdefs/edit/hmm_edit.h"
#include "htkio/base/report.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const bool in_private_dir = [] {
    char templ[] = "/tmp/ghtk_fuzz_hhed_XXXXXX";
    return ::mkdtemp(templ) && ::chdir(templ) == 0;
  }();
  if (!in_private_dir) std::abort();
  ghtk::HmmSet hs = ghtk::fuzz::small_model_set();
  ghtk::Reporter quiet("HHEd", static_cast<std::FILE*>(nullptr), 0);
  ghtk::fuzz::expect_only_htk_errors([&] {
    ghtk::HmmEditor editor(hs, quiet);
    editor.run_script(ghtk::fuzz::text_of(data, size), "fuzz.hed");
    editor.finish();
  });
  return 0;
}
