// Fuzz target: SLF word networks and lattices (text and binary, with
// sub-lattices), written again and flattened.
#include "fuzz/fuzz_input.h"
#include "htkio/slf/slf.h"
#include "lattice/wordnet/net_queries.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  ghtk::fuzz::expect_only_htk_errors([&] {
    ghtk::Lattice lat = ghtk::parse_slf(ghtk::fuzz::text_of(data, size), "fuzz.slf");
    ghtk::format_slf(lat);
    ghtk::expand_sublattices(lat);
  });
  return 0;
}
