// The models as the decoder uses them: per physical HMM its transition
// logs, the predecessor range of each state (HTK's seIndex) and the dense
// indexes of its emitting states, plus the Gaussians that give each
// state's log-likelihood.
//
// For sets of diagonal and full covariance Gaussians, one stream or
// several, the Gaussians are evaluated exactly as HTK 3.4.1 does
// (StreamGaussians: single precision, inverse variances, the dimensions
// summed in order, many Gaussians per vector instruction) and streams and
// mixtures combined as HRec's cPOutP does, so scores and pruning decisions
// agree with HTK bit for bit. Other sets fall back to hmmdefs'
// CompiledHmmSet. Frames are in stream order (to_stream_order).
#pragma once
#include <algorithm>
#include <cstdint>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "hmmdefs/model/hmmset.h"
#include "hmmdefs/model/likelihood.h"
#include "hmmdefs/model/stream_gaussians.h"

namespace ghtk {

struct DecoderHmm {
  std::string name;          // physical name (HTK prints it in alignments)
  int n = 0;                 // states, entry and exit included
  bool tee = false;          // entry->exit transition present
  bool forward_only = false; // no emitting state has a predecessor after it
  // Into DecoderModels' arena, so that the models the decoder steps lie
  // side by side in memory:
  const float* trans = nullptr;  // n*n logs, HTK state i+1 -> j+1 at i*n+j (0-based)
  const int* state = nullptr;    // dense state index of emitting state j (1..n-2)
  const int* lo = nullptr;       // for state j (1..n-1): predecessors lo[j]..hi[j]
  const int* hi = nullptr;
  float t(int i, int j) const { return trans[i * n + j]; }
};

// Per-decoder scratch for the once-per-frame likelihood cache.
struct LikelihoodCache {
  std::vector<float> state;       // values
  std::vector<int> state_stamp;   // frame of each value
  StreamGaussians::Cache gauss;
  void reset() {
    std::fill(state_stamp.begin(), state_stamp.end(), -1);
    std::fill(gauss.block_stamp.begin(), gauss.block_stamp.end(), -1);
    std::fill(gauss.full_stamp.begin(), gauss.full_stamp.end(), -1);
  }
};

class DecoderModels {
 public:
  static constexpr int kBlock = 4;   // Gaussian blocks evaluated together

  // hs must be loaded (indexes set).
  explicit DecoderModels(const HmmSet& hs);

  int vec_size() const { return compiled_.vec_size(); }
  const std::vector<int>& swidth() const { return swidth_; }
  ParmKind parm_kind() const { return parm_kind_; }
  int num_states() const { return compiled_.num_states(); }
  const DecoderHmm& hmm(int i) const { return hmms_[i]; }
  int num_hmms() const { return static_cast<int>(hmms_.size()); }
  // Logical name -> index of its physical model, -1 if unknown.
  int find(const std::string& logical) const;
  bool exact() const { return exact_; }

  LikelihoodCache make_cache() const;
  // Added to every Gaussian's log likelihood (HTK's det of a CMLLR
  // transform applied to the observations: half its log determinant).
  void set_log_det(float det) { det_ = det; }
  // log b_j(x) of dense state j for frame number `stamp`, computed once
  // per frame per state (and per Gaussian group).
  float state_log_prob(int j, const float* x, int stamp, LikelihoodCache& c) const {
    if (c.state_stamp[j] != stamp) {
      c.state[j] = exact_ ? exact_state(j, x, stamp, c)
                          : static_cast<float>(compiled_.state_log_prob(j, x));
      c.state_stamp[j] = stamp;
    }
    return c.state[j];
  }

 private:
  struct Comp {
    int gauss;
    float log_weight;
  };
  struct Stream {
    int first_comp = 0, end_comp = 0;
    float weight = 1.0f;
  };
  float exact_state(int j, const float* x, int stamp, LikelihoodCache& c) const;
  float exact_stream(const Stream& s, const float* x, int stamp, LikelihoodCache& c) const;
  bool build_exact(const HmmSet& hs);

  CompiledHmmSet compiled_;
  std::vector<DecoderHmm> hmms_;
  std::vector<uint32_t> arena_;  // lo, hi, state (int) and trans (float) of each model
  std::unordered_map<std::string, int> logical_;
  ParmKind parm_kind_ = 0;
  std::vector<int> swidth_;

  bool exact_ = false;
  float det_ = 0.0f;
  StreamGaussians gauss_;           // Gaussian m (1-based) is number m-1
  std::vector<int> first_stream_;   // per state (size num_states+2)
  std::vector<char> weighted_;      // per state: stream weights apply
  std::vector<Stream> streams_;
  std::vector<Comp> comps_;
};

}  // namespace ghtk
