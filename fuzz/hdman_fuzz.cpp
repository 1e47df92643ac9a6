// Fuzz target: HDMan's inputs. The bytes as a source script editing a
// small dictionary (merged with a second source under a global script),
// then as a source dictionary read and merged under the tutorial's script.
#include <memory>

#include "fuzz/fuzz_input.h"
#include "htkio/base/report.h"
#include "htkio/dict/dict_merge.h"

namespace {

void merge(const std::string& src1, const std::string& script1, const std::string& global) {
  ghtk::Reporter quiet("HDMan", static_cast<std::FILE*>(nullptr), 0);
  ghtk::DictMergeOptions o;
  o.merge = o.logging = o.phone_list = o.out_syms = o.probs = o.tag_sources = true;
  ghtk::DictMerger m(o, "out", ghtk::parse_dict_script(global, "global.ded", false));
  ghtk::DictScript s1 = ghtk::parse_dict_script(script1, "a.ded", true);
  ghtk::DictSourceOptions so;
  so.raw = s1.raw_input;
  so.input_case = s1.input_case;
  m.add_source(std::make_unique<ghtk::DictSource>(src1, "a", so), std::move(s1));
  m.add_source(std::make_unique<ghtk::DictSource>("A a\nB b c\n", "b", ghtk::DictSourceOptions{}),
               ghtk::DictScript{});
  m.run(quiet);
  m.log_summary();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text = ghtk::fuzz::text_of(data, size);
  const std::string dict = "A ah0 b\nA [X] 0.5 ey1\nB b iy1\nSIL sil\n";
  ghtk::fuzz::expect_only_htk_errors([&] { merge(dict, text, "DC V ah ey\nCR x V b *\nTC\n"); });
  ghtk::fuzz::expect_only_htk_errors([&] { merge(text, "", "AS sp\nRS cmu\nMP sil sil sp\n"); });
  return 0;
}
