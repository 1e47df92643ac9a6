// Fuzz target: label files in HTK, TIMIT and ESPS format (the input's
// length picks the format and the HLABEL options, so seed files stay whole), read and written again.
#include "fuzz/fuzz_input.h"
#include "htkio/labels/label.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const ghtk::LabelFormat kFormats[] = {ghtk::LabelFormat::HTK, ghtk::LabelFormat::TIMIT,
                                               ghtk::LabelFormat::ESPS};
  ghtk::LabelOptions o;
  const size_t pick = size % 48;
  o.source_format = kFormats[pick % 3];
  o.strip_triphones = pick & 0x04;
  o.trans_alt = (pick >> 3) & 1;
  o.trans_lev = (pick >> 4) & 3;
  ghtk::fuzz::expect_only_htk_errors([&] {
    ghtk::Transcription t =
        ghtk::parse_label_text(ghtk::fuzz::text_of(data, size), "fuzz.lab", o);
    ghtk::format_label_text(t);
  });
  return 0;
}
