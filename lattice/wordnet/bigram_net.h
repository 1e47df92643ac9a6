// HBuild -n: a back-off bigram (ARPA text format) as a word network, laid
// out as HTK 3.4.1's HBuild does: node 0 is a !NULL back-off node, then one
// node per unigram in file order; links null->word carry the unigram
// (except to the start word), word->null the back-off weight (0 when none;
// none from the end word), word->word the bigrams (none into the start word).
#pragma once
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "htkio/dict/dict.h"
#include "htkio/slf/slf.h"

namespace ghtk {

// Scores as natural logs rounded to float, as HTK's HLM holds them.
struct BackoffBigram {
  std::vector<std::string> words;                    // unigrams in file order
  std::vector<float> unigram;
  std::vector<std::optional<float>> backoff;         // none: no weight given
  std::vector<std::vector<std::pair<int, float>>> successors;  // sorted by word index
};

BackoffBigram parse_arpa_bigram(const std::string& text, const std::string& origin);

struct BigramNetOptions {
  std::string enter = "!ENTER", exit = "!EXIT";  // -s
  std::optional<std::string> zap_unknown;        // -z with -u's symbol: drop it
};

Lattice build_backoff_bigram(const BackoffBigram& lm, const Dictionary& words,
                             const BigramNetOptions& opt = {});

}  // namespace ghtk
