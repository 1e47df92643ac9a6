// Fuzz target: back-off bigrams (ARPA text) and matrix bigrams, as HBuild
// -n and -m read them (text starting "\\data\\" is read as
// ARPA, anything else as a matrix).
#include "fuzz/fuzz_input.h"
#include "htkio/base/report.h"
#include "lattice/wordnet/bigram_net.h"
#include "lattice/wordnet/matrix_bigram.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text = ghtk::fuzz::text_of(data, size);
  ghtk::Reporter quiet("HBuild", static_cast<std::FILE*>(nullptr), 0);
  ghtk::fuzz::expect_only_htk_errors([&] {
    if (text.find("\\data\\") == std::string::npos) ghtk::parse_matrix_bigram(text, "fuzz.bg", quiet);
    else ghtk::parse_arpa_bigram(text, "fuzz.arpa");
  });
  return 0;
}
