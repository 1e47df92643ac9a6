// Fuzz target: HERest accumulator files, ours and HTK's (binary or text,
// either byte order: the input's length picks), added to the totals of a
// trainer of the golden grasp models (hmm2), whose accumulator files are
// the seeds.
#include "fuzz/fuzz_input.h"
#include "hmmdefs/mmf/mmf.h"
#include "hmmdefs/train/embedded_trainer.h"
#include "htkio/base/report.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string golden = std::string(GHTK_SOURCE_DIR) + "/tests/golden/grasp/htk/";
  ghtk::HmmSet hs =
      ghtk::load_hmm_set({golden + "hmm2/hmmdefs"}, golden + "models.lst", ghtk::MmfConfig{});
  ghtk::Reporter quiet("HERest", static_cast<std::FILE*>(nullptr), 0);
  ghtk::EmbeddedTrainerOptions o;
  const size_t pick = size % 8;
  o.acc_format.binary = !(pick & 1);
  o.acc_format.totals_binary = !(pick & 2);
  o.acc_format.natural_read = pick & 4;
  ghtk::fuzz::expect_only_htk_errors([&] {
    ghtk::EmbeddedTrainer trainer(hs, o, quiet);
    trainer.add_accs(ghtk::fuzz::text_of(data, size), "fuzz.acc");
    trainer.update(quiet);
  });
  return 0;
}
