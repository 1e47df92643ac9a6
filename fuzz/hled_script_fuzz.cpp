// Fuzz target: HLEd edit scripts, run on a short transcription with two
// levels.
#include "fuzz/fuzz_input.h"
#include "htkio/base/report.h"
#include "htkio/labels/label.h"
#include "transcription/editing/edit_script.h"
#include "transcription/editing/label_edit.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const ghtk::Transcription labels = ghtk::parse_label_text(
      "0 100 sil -1 A 2 W1\n100 200 a-b+c -2\n200 300 b 3 B\n300 400 c\n400 500 sil\n", "t.lab",
      ghtk::LabelFormat::HTK);
  ghtk::Reporter quiet("HLEd", static_cast<std::FILE*>(nullptr), 0);
  ghtk::fuzz::expect_only_htk_errors([&] {
    const ghtk::EditScript script =
        ghtk::parse_edit_script(ghtk::fuzz::text_of(data, size), "fuzz.led");
    ghtk::LabelEditor editor(script, ghtk::LabelEditOptions{});
    editor.edit(labels, quiet);
    editor.find_totals();
  });
  return 0;
}
