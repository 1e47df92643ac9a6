// Embedded Baum-Welch re-estimation of a whole HMM set from continuous
// utterances and their transcriptions (HTK's HERest engine):
//
//   EmbeddedTrainer tr(hs, options, rep);
//   auto ws = tr.make_workspace();                 // one per thread
//   for each utterance: tr.accumulate(*ws, tr.model_sequence(labels), obs, name, rep);
//   tr.add_totals(*ws);                            // or tr.add_accs(...)
//   tr.format_stats();  tr.update(rep);  save_hmm_set(hs, ...)
//
// Utterances may be accumulated on several threads, each with its own
// workspace; totals are exact fixed-point sums (accumulators.h), so every
// thread count gives the same bytes, and so do sharded runs merged from -p
// accumulator files.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "hmmdefs/model/hmmset.h"
#include "hmmdefs/train/accumulators.h"
#include "hmmdefs/train/flat_set.h"
#include "hmmdefs/train/forward_backward.h"
#include "hmmdefs/train/htk_acc_file.h"
#include "htkio/labels/label.h"
#include "htkio/parm/parm.h"

namespace ghtk {

class Config;
class Reporter;

struct EmbeddedTrainerOptions {
  fb::PruneSettings prune;
  fb::UpdateFlags update;
  double min_var = 0.0;         // -v (used when there is no varFloor macro)
  double mix_weight_floor = 0;  // -w f, already multiplied by MINMIX
  int min_examples = 3;         // -m
  // -p N writes HTK's accumulator file format instead of our exact one
  // (HEREST: ACCFORMAT = HTK); -p 0 reads either.
  bool htk_acc_files = false;
  HtkAccFormat acc_format;      // HTK's binary/text and byte-order settings

  // The configuration's settings: HFWDBKWD/HFB pruning (PRUNEINIT, PRUNEINC,
  // PRUNELIM, MINFORPROB), HEREST: ACCFORMAT (HTK or EXACT; HtkError 2319
  // otherwise), HTRAIN/HEREST: BINARYACCFORMAT, HTRAIN: NATURALREADORDER /
  // NATURALWRITEORDER.
  static EmbeddedTrainerOptions from_config(const Config& cfg);
};

// Parses HERest's -u letters (t m v w, a: adaptation transforms; s p,
// HTK's semi-tied and MAP modes, refused). Throws HtkError 2320 on an unknown letter.
fb::UpdateFlags parse_update_flags(const std::string& letters);

class EmbeddedTrainer {
 public:
  // hs must be loaded; continuous-density systems with diagonal or full
  // covariances, any number of streams (HtkError 7399 otherwise).
  EmbeddedTrainer(HmmSet& hs, const EmbeddedTrainerOptions& options, Reporter& rep);
  ~EmbeddedTrainer();

  // What one thread uses: the forward-backward buffers, one utterance's
  // statistics and the thread's totals.
  struct Workspace {
    Workspace(const fb::FlatSet& set, const AccLayout& layout, const EmbeddedTrainerOptions& o,
              size_t n_models);
    fb::ForwardBackward fb;
    UttAccum utt;
    AccTotals totals;
  };
  std::unique_ptr<Workspace> make_workspace() const;
  // The physical models of the transcription's first alternative (HTK's
  // CreateInsts); empty when it has no labels. HtkError 7321 for a label
  // with no model.
  std::vector<int> model_sequence(const Transcription& tr) const;
  // Forward-backward of obs (utterance `name`, checked against the set:
  // HtkError 7350; frames in stream order) through the models; its
  // statistics go to ws.totals. With update_obs (HERest -r: the same frames
  // in a second parameterisation) the means and variances gather those.
  // Prints HTK's per-utterance trace lines on rep. False when no path
  // survives the beams (HTK skips the utterance).
  bool accumulate(Workspace& ws, const std::vector<int>& models, const Observations& obs,
                  const std::string& name, Reporter& rep,
                  const Observations* update_obs = nullptr) const;
  // Adds a workspace's totals (any order gives the same sums).
  void add_totals(const Workspace& ws);
  // The -p N accumulator file (ours, or HTK's with HEREST: ACCFORMAT = HTK).
  std::string format_accs() const;
  // -p 0: adds the totals of an accumulator file (ours or HTK's, told apart
  // by their first bytes) read from path.
  void add_accs(const std::string& data, const std::string& path);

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
  // The Gaussian of flat index g (fb::ComponentSink's numbers).
  MixPdf* gaussian(int g) const;

 private:
  struct Binding;  // flat index -> HmmSet objects
  struct Builder;  // HmmSet -> flat view
  struct UpdatePass;
  HtkAccFormat htk_format() const;
  // update()'s steps for model mi (flat index), at HTK's seams.
  void update_trans(size_t mi, UpdatePass& pass, Reporter& rep);
  void update_weights(size_t mi, UpdatePass& pass, Reporter& rep);
  void floor_mixes(StreamElem& se) const;
  void update_vars(size_t mi, UpdatePass& pass, Reporter& rep);
  void update_means(size_t mi, UpdatePass& pass, Reporter& rep);
  template <class F>
  void for_used_components(size_t mi, F f) const;
  HmmSet& hs_;
  EmbeddedTrainerOptions opts_;
  fb::FlatSet flat_;
  AccLayout layout_;
  AccTotals totals_;
  uint64_t fingerprint_ = 0;
  std::unique_ptr<Binding> bind_;
};

}  // namespace ghtk
