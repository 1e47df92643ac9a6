// Loads an MMF with an HMM list and prints how many models and states it
// holds; HTK's error text on failure.
#include <cstdio>

#include "hmmdefs/mmf/mmf.h"
#include "htkio/base/error.h"

int main(int argc, char** argv) {
  if (argc != 3) return 2;
  try {
    ghtk::HmmSet hs = ghtk::load_hmm_set({argv[1]}, argv[2], ghtk::MmfConfig{});
    int states = 0;
    for (const ghtk::HmmDef* h : hs.physical_hmms()) states += h->num_states - 2;
    std::printf("%zu models, %d emitting states\n", hs.physical_hmms().size(), states);
  } catch (const ghtk::HtkError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
  return 0;
}
