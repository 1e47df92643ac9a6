// Fuzz target: HHEd edit scripts (commands and item lists) on a small
// model set. Commands that write files (CO) write into a private directory.
// Scripts that mix up to more than 64 components are skipped: a mix-up to
// millions of components is valid and takes time quadratic in the count,
// in HTK as here (each split looks for the heaviest component), which is
// not a finding.
#include <unistd.h>

#include <cstdlib>
#include <regex>
#include <string>

#include "fuzz/fuzz_input.h"
#include "fuzz/fuzz_models.h"
#include "hmmdefs/edit/hmm_edit.h"
#include "htkio/base/report.h"

namespace {

bool mixes_up_far(const std::string& script) {
  static const std::regex kMixUp(R"(MU\s*\+?\s*(\d+))");
  for (std::sregex_iterator it(script.begin(), script.end(), kMixUp), end; it != end; ++it)
    if ((*it)[1].length() > 2 || std::stoi((*it)[1]) > 64) return true;
  return false;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string script = ghtk::fuzz::text_of(data, size);
  if (mixes_up_far(script)) return 0;
  static const bool in_private_dir = [] {
    char templ[] = "/tmp/ghtk_fuzz_hhed_XXXXXX";
    return ::mkdtemp(templ) && ::chdir(templ) == 0;
  }();
  if (!in_private_dir) std::abort();
  ghtk::HmmSet hs = ghtk::fuzz::small_model_set();
  ghtk::Reporter quiet("HHEd", static_cast<std::FILE*>(nullptr), 0);
  ghtk::fuzz::expect_only_htk_errors([&] {
    ghtk::HmmEditor editor(hs, quiet);
    editor.run_script(script, "fuzz.hed");
    editor.finish();
  });
  return 0;
}
