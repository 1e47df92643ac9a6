// Fuzz target: HTK parameter files (header, compression, CRC, byte order)
// read with conversion to a target kind picked by
// the input's length (so seed files stay whole).
#include "fuzz/fuzz_input.h"
#include "htkio/base/config.h"
#include "htkio/parm/parm.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const char* const kTargets[] = {"", "USER", "USER_D_A", "USER_Z", "USER_N_D", "MFCC_E_D_A_Z",
                                         "ANON_D", "FBANK_0"};
  ghtk::Config cfg;
  const size_t pick = size % 16;
  if (*kTargets[pick & 7]) cfg.set("", "TARGETKIND", kTargets[pick & 7]);
  if (pick & 8) cfg.set("", "NATURALREADORDER", "T");
  const std::string path = ghtk::fuzz::temp_file_with(ghtk::fuzz::text_of(data, size));
  ghtk::fuzz::expect_only_htk_errors([&] { ghtk::read_observations(path, cfg); });
  return 0;
}
