// HSGen: random sentences from a word network, as HTK 3.4.1's HSGen
// generates them (same random number generator, same choices, same
// statistics), so with the same seed the output is HTK's.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "htkio/dict/dict.h"
#include "htkio/slf/slf.h"
#include "lattice/wordnet/net_queries.h"

namespace ghtk {

// drand48/srand48 (the POSIX 48-bit linear congruential generator HTK's
// RandomValue uses on Unix).
class Rand48 {
 public:
  explicit Rand48(long seed) { this->seed(seed); }
  void seed(long s) { x_ = (static_cast<uint64_t>(static_cast<uint32_t>(s)) << 16) | 0x330E; }
  double next() {
    x_ = (0x5DEECE66DULL * x_ + 0xB) & ((1ULL << 48) - 1);
    return static_cast<double>(x_) / static_cast<double>(1ULL << 48);
  }

 private:
  uint64_t x_;
};

struct SentenceGenOptions {
  int count = 100;          // -n
  bool line_numbers = false;  // -l
  bool quiet = false;       // -q
  bool stats = false;       // -s
  long seed = 0;            // HTK seeds with time(NULL) % 257
  int trace = 0;            // 1: per-sentence headers, 2: each choice
  bool keep_sentences = false;
};

struct SentenceGenResult {
  std::string output;               // what HSGen prints
  std::vector<WordSeq> sentences;   // node words, when keep_sentences
  double entropy = 0, perplexity = 0;
  int min_len = 0, max_len = 0;
  double average_len = 0;
};

// Throws HtkError 8251 when a network word is not in the dictionary (HTK
// reads the network against it) and 3420 for a network without a start.
SentenceGenResult generate_sentences(const Lattice& lat, const Dictionary& dict,
                               const SentenceGenOptions& opt, const std::string& lat_name = "",
                               const std::string& dict_name = "");

}  // namespace ghtk
