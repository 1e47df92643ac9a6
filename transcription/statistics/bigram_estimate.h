// HLStats' bigram language models from its counts: the matrix bigram
// (floored, written in HTK's old HVite format) and the back-off bigram
// (absolute discounting, unigram floor and count threshold, written as an
// ARPA file), each computed in HTK 3.4.1's precision and order so the
// files agree with HTK's to the last digit; -T 4 traces their entropies.
#pragma once
#include <string>

#include "htkio/base/report.h"
#include "transcription/statistics/label_stats.h"

namespace ghtk {

struct BigramOptions {
  float floor = 0.0f;       // -f: matrix bigram floor probability
  float uni_floor = 1.0f;   // -u: back-off unigram floor count
  int threshold = 0;        // -t: bigram counts above this are kept
  float discount = 0.5f;    // DISCOUNT
};

// The file texts; traces (flag 4) go to rep.
std::string matrix_bigram_text(const LabelStats& st, const BigramOptions& opt, Reporter& rep);
std::string backoff_bigram_text(const LabelStats& st, const BigramOptions& opt, Reporter& rep);

}  // namespace ghtk
