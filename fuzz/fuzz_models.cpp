#include "fuzz/fuzz_models.h"

#include "fuzz/fuzz_input.h"
#include "hmmdefs/mmf/mmf.h"

namespace ghtk::fuzz {

HmmSet small_model_set() {
  static const char* kMmf =
      "~o <STREAMINFO> 1 2 <VECSIZE> 2 <NULLD> <USER> <DIAGC>\n"
      "~v \"varFloor1\" <VARIANCE> 2 0.01 0.01\n"
      "~h \"a\" <BEGINHMM> <NUMSTATES> 5\n"
      "<STATE> 2 <MEAN> 2 0 0 <VARIANCE> 2 1 1\n"
      "<STATE> 3 <NUMMIXES> 2 <MIXTURE> 1 0.6 <MEAN> 2 1 1 <VARIANCE> 2 1 2\n"
      "<MIXTURE> 2 0.4 <MEAN> 2 -1 0 <VARIANCE> 2 2 1\n"
      "<STATE> 4 <MEAN> 2 2 2 <VARIANCE> 2 1 1\n"
      "<TRANSP> 5\n0 1 0 0 0\n0 0.6 0.4 0 0\n0 0 0.6 0.4 0\n0 0 0 0.7 0.3\n0 0 0 0 0\n<ENDHMM>\n"
      "~h \"b\" <BEGINHMM> <NUMSTATES> 4\n"
      "<STATE> 2 <MEAN> 2 5 5 <VARIANCE> 2 1 1\n"
      "<STATE> 3 <MEAN> 2 6 4 <VARIANCE> 2 1 1\n"
      "<TRANSP> 4\n0 1 0 0\n0 0.5 0.5 0\n0 0 0.5 0.5\n0 0 0 0\n<ENDHMM>\n";
  return load_hmm_set({temp_file_with(kMmf)}, "", MmfConfig{});
}

}  // namespace ghtk::fuzz
