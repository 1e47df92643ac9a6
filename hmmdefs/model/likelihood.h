// Observation likelihoods as HTK computes them (HModel OutP/SOutP/MOutP):
// Gaussians with diagonal, inverse-diagonal or full covariance, mixtures
// summed in the log domain with weights <= MINMIX skipped, streams combined
// with stream weights; gConst and variance floors.
#pragma once
#include <vector>

#include "hmmdefs/model/hmmset.h"
#include "htkio/base/log_math.h"

namespace ghtk {

// gConst = n log(2 pi) + log|Sigma|, computed in single precision as HTK
// (FixDiagGConst and friends). Full covariance: from the inverse matrix.
void fix_gconst(MixPdf& mp);
// Fixes the gConst of every Gaussian used with weight > MINMIX.
void fix_all_gconsts(HmmSet& hs);

// HTK ApplyVFloor: raises every variance below ~v "varFloor<s>" to it and
// refreshes the gConsts. HtkError 7023 if a floor macro is missing or has
// the wrong size. Returns the number of floored elements.
int apply_var_floor(HmmSet& hs);

// Reference computations on the data model, one call per value.
// x points at the stream's part of the observation.
double gaussian_log_prob(const MixPdf& mp, const float* x);
double stream_log_prob(const StreamElem& se, const float* x);
// frame: the whole observation vector; streams are consecutive in it.
double state_log_prob(const HmmOptions& opts, const StateInfo& si, const float* frame);

// A flattened copy of a set's Gaussians for inner loops: means and inverse
// variances contiguous, log mixture weights precomputed, nothing allocated
// per call. Build after set_indexes() (load_hmm_set does it); rebuild after
// the parameters change.
class CompiledHmmSet {
 public:
  explicit CompiledHmmSet(const HmmSet& hs);

  int vec_size() const { return vec_size_; }
  int num_states() const { return static_cast<int>(states_.size()) - 1; }
  int num_gaussians() const { return static_cast<int>(gauss_.size()) - 1; }

  // log b(x) of the state with StateInfo::index j (1..num_states()).
  double state_log_prob(int j, const float* frame) const;
  // log N(x; mu, Sigma) + nothing else, of the Gaussian with MixPdf::index
  // m (1..num_gaussians()); x is the stream's part of the observation.
  double gaussian_log_prob(int m, const float* x) const;

 private:
  struct Gauss {
    int offset = 0;       // into mean_/ivar_ (diagonal) or full_ (full)
    int dim = 0;
    bool full = false;
    float gconst = 0.0f;
  };
  struct Comp {
    int gauss;            // index into gauss_
    float log_weight;
  };
  struct Stream {
    int first_comp = 0, num_comp = 0;
    int x_offset = 0;     // where this stream starts in the frame
    float weight = 1.0f;
  };
  struct State {
    int first_stream = 0, num_streams = 0;
    bool weighted = false;   // stream weights apply (multi-stream or <SWEIGHTS>)
  };
  double stream_log_prob(const Stream& s, const float* frame) const;

  int vec_size_ = 0;
  std::vector<float> mean_, ivar_;   // diagonal Gaussians, contiguous
  std::vector<float> full_;          // full: mean then packed inverse covariance
  std::vector<Gauss> gauss_;         // [0] unused
  std::vector<Comp> comps_;
  std::vector<Stream> streams_;
  std::vector<State> states_;        // [0] unused
};

}  // namespace ghtk
