// Baum-Welch accumulators, laid out as one flat array of blocks:
//   transition matrix (N states): N occupations (states 1..N) then N*N
//     transition counts (row i, column j);
//   stream of a state: occupation, then one count per mixture component;
//   mean vector: occupation, then width sums of gamma*(x - mean);
//   variance vector: occupation, then width sums of gamma*(x - mean)^2
//     (a full covariance: the lower triangle of gamma*(x-mean)(x-mean)',
//     row by row).
// (Means and variances are accumulated around the current mean, as HTK
// does, which keeps the variance update well conditioned.)
//
// One utterance is accumulated in double precision (UttAccum, touching
// only the blocks it uses), then added to the totals (AccTotals) in 2^-56
// fixed point held in 128-bit integers. Integer addition is exact and
// associative, so the totals, and the models made from them, are the
// same bytes whatever the order of utterances, the number of threads or
// the split into -p accumulator files.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "hmmdefs/train/flat_set.h"

namespace ghtk {

struct AccLayout {
  std::vector<size_t> trans_off, stream_off, mean_off, var_off;
  std::vector<size_t> block_off, block_len;  // all blocks, in the order above
  size_t size = 0;
  int dim = 0;
  // Assigns acc block numbers in set (FlatTrans::acc, FlatStream::acc) and
  // builds the layout.
  static AccLayout build(fb::FlatSet& set);
  int mean_block(int v) const { return static_cast<int>(trans_off.size() + stream_off.size() + v); }
  int var_block(int v) const {
    return static_cast<int>(trans_off.size() + stream_off.size() + mean_off.size() + v);
  }
};

// Statistics of one utterance, in double precision. Blocks are zeroed
// lazily: touch() registers a block the first time the utterance uses it.
class UttAccum {
 public:
  explicit UttAccum(const AccLayout& layout);
  double* block(int b) {
    if (stamp_[b] != gen_) {
      stamp_[b] = gen_;
      touched_.push_back(b);
      double* p = &val_[layout_->block_off[b]];
      for (size_t i = 0; i < layout_->block_len[b]; ++i) p[i] = 0.0;
    }
    return &val_[layout_->block_off[b]];
  }
  // One more example (occurrence in a transcription) of a physical model.
  void add_example(int model) { example_models_.push_back(model); }
  // Forgets everything (start of an utterance, or after a failed one).
  void clear();
  const AccLayout& layout() const { return *layout_; }
  double log_prob = 0.0;  // total log likelihood of the utterance
  double jacobian = 0.0;  // the input transform's log determinant term, added after it
  int frames = 0;

 private:
  friend class AccTotals;
  const AccLayout* layout_;
  std::vector<double> val_;
  std::vector<unsigned> stamp_;
  unsigned gen_ = 1;
  std::vector<int> touched_;
  std::vector<int> example_models_;
};

// Totals over utterances, exact fixed point.
class AccTotals {
 public:
  AccTotals() = default;
  AccTotals(const AccLayout& layout, size_t n_models);
  // Adds an utterance (its stats, log probability, frames, examples).
  // Throws HtkError 7399 if a value is too large for the fixed point.
  void add(const UttAccum& u);
  void add(const AccTotals& other);
  // Totals given as plain values (read from another tool's files).
  static AccTotals from_values(const std::vector<double>& values,
                               const std::vector<int64_t>& examples, double log_prob,
                               int64_t frames);
  double value(size_t i) const;
  double log_prob() const;
  int64_t frames() const { return frames_; }
  int64_t utterances() const { return utterances_; }
  int64_t examples(size_t model) const { return examples_[model]; }
  size_t size() const { return val_.size(); }

  // The -p accumulator file's bytes: a header naming the format and a
  // fingerprint of the model set (so files of another set are refused),
  // then the totals.
  std::string format(uint64_t fingerprint) const;
  // The totals in the bytes of such a file (read from path); throws
  // HtkError 7350 naming the file when it is not an accumulator file,
  // 7351 when it belongs to another model set (fingerprint or size differ).
  static AccTotals parse(const std::string& data, const std::string& path, uint64_t fingerprint,
                         size_t size, size_t n_models);

 private:
  std::vector<__int128> val_;
  std::vector<int64_t> examples_;
  __int128 log_prob_ = 0;
  int64_t frames_ = 0, utterances_ = 0;
};

// A 64-bit fingerprint of a flat set's structure and model names: accumulator
// files from a set with a different structure are refused.
uint64_t set_fingerprint(const fb::FlatSet& set, const AccLayout& layout);

}  // namespace ghtk
