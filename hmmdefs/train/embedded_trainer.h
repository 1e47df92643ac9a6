// HERest's library side: embedded Baum-Welch re-estimation of a whole HMM
// set from continuous utterances and their transcriptions.
//
//   Trainer tr(hs, options);
//   tr.accumulate(data_files, labels, cfg, rep);   // or tr.add_acc_file(...)
//   tr.write_stats(path);  tr.update(rep);  save_hmm_set(hs, ...)
//
// Accumulation may run on several threads (utterances are shared out, each
// thread has its own workspace and totals); totals are exact fixed-point
// sums (accum.h), so every thread count gives the same bytes, and so do
// sharded runs merged from -p accumulator files.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "hmmdefs/train/accumulators.h"
#include "hmmdefs/train/htk_acc_file.h"
#include "hmmdefs/train/forward_backward.h"
#include "hmmdefs/train/flat_set.h"
#include "hmmdefs/model/hmmset.h"

namespace ghtk {

class Config;
class LabelStore;
class Reporter;

struct HERestOptions {
  fb::PruneSettings prune;
  fb::UpdateFlags update;
  double min_var = 0.0;         // -v (used when there is no varFloor macro)
  double mix_weight_floor = 0;  // -w f, already multiplied by MINMIX
  int min_examples = 3;         // -m
  int threads = 1;              // -j
  // -p N writes HTK's accumulator file format instead of our exact one
  // (HEREST: ACCFORMAT = HTK); -p 0 reads either.
  bool htk_acc_files = false;
  HtkAccFormat acc_format;      // HTK's binary/text and byte-order settings
};

// Parses HERest's -u letters (t m v w; a s p are HTK's adaptation modes,
// refused). Throws HtkError 2320 on an unknown letter.
fb::UpdateFlags parse_update_flags(const std::string& letters);

class Trainer {
 public:
  // hs must be loaded; only single-stream, diagonal-covariance continuous
  // systems are supported (HtkError 7399 otherwise).
  Trainer(HmmSet& hs, const HERestOptions& options, Reporter& rep);
  ~Trainer();

  // Forward-backward over each data file against its transcription from
  // labels; adds to the totals. Prints HTK's per-utterance trace lines (at
  // trace 1) in file order whatever the thread count. Utterances that
  // cannot be aligned are warned about and skipped. Returns the number
  // skipped.
  int accumulate(const std::vector<std::string>& data_files, const LabelStore& labels,
                 const Config& cfg, Reporter& rep);
  // -p N: writes the totals; -p 0: adds a file made by save_accs (ours
  // or HTK's format, told apart by their first bytes).
  void save_accs(const std::string& path) const;
  void add_acc_file(const std::string& path);

  // The -s statistics file (model number, name, examples, occupation of
  // each emitting state), models in HTK's scan order.
  std::string format_stats() const;
  // Re-estimates the models from the totals (HTK's MLUpdateModels):
  // warnings for models with too few examples, floors variances, prints
  // HTK's floored-variance summary at trace 1.
  void update(Reporter& rep);

  double total_log_prob() const { return totals_.log_prob(); }
  int64_t total_frames() const { return totals_.frames(); }
  int64_t utterances() const { return totals_.utterances(); }
  const fb::FlatSet& flat() const { return flat_; }

 private:
  struct Binding;  // flat index -> HmmSet objects
  HtkAccFormat htk_format() const;
  HmmSet& hs_;
  HERestOptions opts_;
  fb::FlatSet flat_;
  AccLayout layout_;
  AccTotals totals_;
  uint64_t fingerprint_ = 0;
  std::unique_ptr<Binding> bind_;
};

}  // namespace ghtk
