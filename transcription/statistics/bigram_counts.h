// HLStats' bigram counts, kept as HTK keeps them: a hash table of (word,
// previous word) pairs whose layout decides the order in which the counts
// following each word are summed (and so the last bits of back-off
// weights); the order is reproduced, not the table.
#pragma once
#include <cstddef>
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

namespace ghtk {

class BigramCounts {
 public:
  // hash_size: HLStats -h (0 small, 1 medium, 2 large).
  explicit BigramCounts(int hash_size = 0);
  void add(int word, int previous);
  size_t num_pairs() const { return pairs_.size(); }

  struct Follower {
    int word;
    int count;
  };
  // For each previous word 1..num_words, its followers in HTK's order
  // (pairs whose previous word is 0, "!NULL", are left out as HTK does).
  std::vector<std::vector<Follower>> by_previous(int num_words) const;

 private:
  struct Pair {
    int word, previous, count;
    uint32_t bucket;
  };
  uint32_t table_size_;
  std::vector<Pair> pairs_;  // in creation order
  std::map<std::pair<int, int>, size_t> index_;
};

}  // namespace ghtk
