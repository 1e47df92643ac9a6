// Embedded forward-backward over one utterance (HTK's HFB): the models of
// the transcription are joined into one composite model, the backward
// pass is pruned with HTK's beam (-t beam inc limit, retrying with a wider
// beam when no path survives), and the forward pass accumulates the
// statistics of every model instance into an UttAccum.
//
// A ForwardBackward object is a workspace: its buffers grow to the
// largest utterance seen and are reused, so nothing is allocated per
// frame. Use one per thread.
#pragma once
#include <string>
#include <vector>

#include "hmmdefs/train/accumulators.h"
#include "hmmdefs/train/flat_set.h"
#include "htkio/base/report.h"

namespace ghtk::fb {

struct PruneSettings {
  double init = kNoPrune, inc = 0.0, limit = kNoPrune;
  // HTK's MINFORPROB (-c): models whose best alpha.beta falls more than
  // this below the utterance probability leave the forward beam, and
  // mixture components with a smaller posterior are not accumulated.
  double min_frwd = 10.0;
};

// Which statistics to gather (HERest -u; xform: -u a, the components'
// occupations go to a ComponentSink).
struct UpdateFlags {
  bool trans = true, means = true, vars = true, weights = true;
  bool xform = false;
};

// Receives every mixture component's occupation lr at frame t (1-based)
// with its stream's observation, in HTK's order (HFB's AccAdaptFrame).
class ComponentSink {
 public:
  virtual ~ComponentSink() = default;
  virtual void add(int gauss, int t, double lr, const float* obs) = 0;
};

class ForwardBackward {
 public:
  ForwardBackward(const FlatSet& set, PruneSettings prune, UpdateFlags flags);

  // Aligns observations (T frames x set.dim, row-major floats, in stream
  // order) with the model sequence (physical model indices) and adds the
  // statistics to acc. With update_obs (HERest -r) the means and variances
  // gather those frames instead (same size), the alignment still obs.
  // Returns false, after HTK's trace lines (at trace level 1) and warning
  // 7324 through rep, when the utterance cannot be aligned: too few
  // frames for the models, or no path inside the largest beam. acc is
  // left untouched then. data_name is used in messages.
  bool run(const std::vector<int>& models, const float* obs, const float* update_obs, int T,
           UttAccum& acc, Reporter& rep, const std::string& data_name);
  // With flags.xform, where the component occupations go (null: nowhere).
  void set_sink(ComponentSink* sink) { sink_ = sink; }
  // Added to every Gaussian's log density (HTK's det of a CMLLR input
  // transform that the caller has applied to the aligned observations).
  void set_log_det(float det) { det_ = det; }

 private:
  struct Column {  // one time's slice of a per-model array
    size_t pos = 0;
    int lo = 0, hi = -1;  // models covered
  };
  bool backward(double thresh);
  void set_out_probs(int t, int q_hi, int q_lo);
  void forward(UttAccum& acc, Reporter& rep);
  void accumulate(int t, int q, UttAccum& acc);
  double max_model_prob(int q, int t, int minq) const;
  double state_prob(int s, const float* x);
  float stream_prob(int st, const float* x);
  float gauss_prob(int g, const float* x) {
    return set_.gaussians.log_prob(g, x, stamp_, gcache_) + det_;
  }
  void accumulate_stream(int st, double initx, double other, double occ, const float* x,
                         const float* ot, UttAccum& acc);
  void accumulate_gaussian(int g, double lr, const float* ot, UttAccum& acc) const;
  double* beta(int t, int q) { return &beta_buf_[bcol_[t].pos + off_[q] - off_[bcol_[t].lo]]; }
  const double* beta(int t, int q) const {
    return &beta_buf_[bcol_[t].pos + off_[q] - off_[bcol_[t].lo]];
  }
  bool has_beta(int t, int q) const { return q >= q_lo_[t] && q <= q_hi_[t]; }
  // Output log probabilities of model q's states at t, indexed j-1.
  const double* out_row(int t, int q) const {
    return &out_buf_[ocol_[t].pos + off_[q] - off_[ocol_[t].lo]];
  }
  double out(int t, int q, int j) const { return out_row(t, q)[j - 1]; }
  const FlatModel& model(int q) const { return set_.models[seq_[q]]; }
  const FlatTrans& tr(int q) const { return set_.trans[model(q).trans]; }

  const FlatSet& set_;
  PruneSettings prune_;
  UpdateFlags flags_;
  ComponentSink* sink_ = nullptr;
  float det_ = 0.0f;
  int t_ = 0;  // the frame being accumulated
  // Current utterance.
  std::vector<int> seq_;      // 1..Q: physical model per position
  std::vector<int> off_;      // 1..Q+1: first composite state of each model
  std::vector<int> min_dur_;  // 1..Q
  int Q_ = 0, T_ = 0;
  const float* obs_ = nullptr;
  const float* update_obs_ = nullptr;
  double pr_ = 0.0;  // total log likelihood of the utterance (the backward pass's P(O))
  // Beam limits (1..T) and the stored columns.
  std::vector<int> q_lo_, q_hi_;
  std::vector<Column> bcol_, ocol_;
  std::vector<double> beta_buf_, out_buf_;
  std::vector<double> max_p_;
  // Per-frame likelihood caches, shared structures computed once. With
  // several streams a state met again in the same frame gets HTK's value
  // for a state seen before (state_seen_).
  std::vector<double> state_cache_, state_seen_;
  std::vector<long> state_stamp_;
  std::vector<float> stream_cache_;  // stream log densities, per stream
  std::vector<long> stream_stamp_;
  std::vector<double> comp_cache_;  // component log densities, per comp
  std::vector<long> comp_stamp_;    // per stream
  StreamGaussians::Cache gcache_;
  long stamp_ = 0;
  // Forward pass: two alpha columns over all composite states.
  std::vector<double> alpha_, alpha1_;
  std::vector<double> occt_;  // state occupations at time t of the model being accumulated
};

}  // namespace ghtk::fb
