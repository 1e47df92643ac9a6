#include "transcription/statistics/bigram_counts.h"

#include <algorithm>
#include <numeric>

namespace ghtk {
namespace {

const uint32_t kTableSizes[] = {87793, 188281, 715249};

}  // namespace

BigramCounts::BigramCounts(int hash_size) : table_size_(kTableSizes[hash_size]) {}

void BigramCounts::add(int word, int previous) {
  auto [it, fresh] = index_.try_emplace({word, previous}, pairs_.size());
  if (fresh) {
    // HTK's hash of (word, previous), in unsigned 32-bit arithmetic.
    uint32_t h = (0u + static_cast<uint32_t>(word)) % table_size_;
    h = ((h << 16) + static_cast<uint32_t>(previous)) % table_size_;
    pairs_.push_back({word, previous, 0, h});
  }
  ++pairs_[it->second].count;
}

// HTK walks its buckets in order (newest entry first in each) and pushes
// each pair onto the front of its previous word's list: each list ends up
// in descending bucket order, oldest first within a bucket.
std::vector<std::vector<BigramCounts::Follower>> BigramCounts::by_previous(int num_words) const {
  std::vector<size_t> order(pairs_.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    if (pairs_[a].bucket != pairs_[b].bucket) return pairs_[a].bucket > pairs_[b].bucket;
    return a < b;
  });
  std::vector<std::vector<Follower>> lists(num_words + 1);
  for (size_t i : order) {
    const Pair& p = pairs_[i];
    if (p.previous != 0) lists[p.previous].push_back({p.word, p.count});
  }
  return lists;
}

}  // namespace ghtk
