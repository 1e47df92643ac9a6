// HBuild -m: a matrix bigram (HTK's old HVite format: one row per word,
// "word p1 p2 ... pN", "p*k" repeating p k times; the first row is the
// start word, the last the end word) as a word network laid out as HTK
// 3.4.1's HBuild does: one node per word, a link from every word but the
// end word to every word but the start word (none start->end), l = ln(p).
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "htkio/base/report.h"
#include "htkio/dict/dict.h"
#include "htkio/slf/slf.h"

namespace ghtk {

struct MatrixBigram {
  std::vector<std::string> words;
  std::vector<std::vector<float>> logprob;  // [from][to], ln p as float; -1e10 for 0
};

// HtkError naming file and line on bad input; rows not summing to 1 (+-0.01)
// are warned about (-8151) as HTK does; an ARPA file (a \data\ line) is
// refused (3030).
MatrixBigram parse_matrix_bigram(const std::string& text, const std::string& origin, Reporter& r);

// enter/exit must be the first/last word; zap_unknown: a word left out.
Lattice build_matrix_bigram(const MatrixBigram& bg, const Dictionary& words, const std::string& enter,
                            const std::string& exit, const std::optional<std::string>& zap_unknown);

}  // namespace ghtk
