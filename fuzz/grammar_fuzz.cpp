// Fuzz target: HParse grammars compiled to word networks (V1 compatibility
// mode when the input's length is odd), written as SLF.
#include "fuzz/fuzz_input.h"
#include "htkio/slf/slf.h"
#include "lattice/wordnet/grammar.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  ghtk::GrammarOptions o;
  o.compat = size & 1;
  ghtk::fuzz::expect_only_htk_errors([&] {
    ghtk::CompiledGrammar g =
        ghtk::compile_grammar(ghtk::fuzz::text_of(data, size), "fuzz.gram", o);
    ghtk::format_slf(g.lattice);
  });
  return 0;
}
