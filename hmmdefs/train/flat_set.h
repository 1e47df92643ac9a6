// A flat, training-oriented view of an HMM set: what the forward-backward
// pass and the accumulators need, laid out for speed. Sharing (tied
// transition matrices, states, mixture components, mean and variance
// vectors) is kept as shared indices, so statistics of a tied structure
// are pooled in one accumulator block and it is updated once.
#pragma once
#include <cmath>
#include <string>
#include <vector>

#include "hmmdefs/model/gauss_blocks.h"
#include "htkio/base/log_math.h"

namespace ghtk::fb {

constexpr double kNoPrune = 1.0e20;   // "no pruning" beam

struct MixComp {
  int gauss = 0;             // index into FlatSet gaussian arrays
  double weight = 1.0;       // linear weight
  double log_weight = 0.0;   // log weight (LZERO when weight is 0)
};

struct FlatState {
  int first_comp = 0, n_comp = 0;  // range in FlatSet::comps
  int acc = 0;                     // accumulator block (occupation, weights)
};

struct FlatTrans {
  int n = 0;                     // number of states N (entry and exit included)
  std::vector<double> log_a;     // N*N, row-major, index (i-1)*N + (j-1)
  int min_dur = 0;               // fewest frames needed to pass through
  int acc = 0;                   // accumulator block
  double a(int i, int j) const { return log_a[(i - 1) * n + (j - 1)]; }
  // The transitions that exist (log_a > LSMALL), so inner loops skip the
  // zeros; every list is in ascending state order, the order HTK sums in.
  struct Arc {
    int from, to;
    double a;
  };
  std::vector<int> succ_off, pred_off;  // per state 1..N: ranges, size N+2
  std::vector<Arc> succ;  // emitting i -> emitting j, grouped by i
  std::vector<Arc> pred;  // emitting i -> emitting j, grouped by j
  std::vector<Arc> all;   // i in 1..N-1, j in 2..N, row-major
  void index_arcs();
};

struct FlatModel {
  std::string name;          // physical name
  int n_states = 0;          // N
  int trans = 0;             // index into FlatSet::trans
  std::vector<int> states;   // emitting states 2..N-1 -> FlatSet::states
};

struct FlatSet {
  int dim = 0;
  int max_mix = 1;           // largest number of components of any state
  std::vector<FlatModel> models;
  std::vector<FlatTrans> trans;
  std::vector<FlatState> states;
  std::vector<MixComp> comps;
  // Gaussians (one per distinct mixture component pdf).
  std::vector<int> gauss_mean;   // distinct mean vector of each Gaussian
  std::vector<int> gauss_var;    // distinct variance vector of each Gaussian
  std::vector<double> mean;      // gaussians x dim, contiguous (accumulation)
  std::vector<float> gconst;     // per Gaussian
  int n_mean_vecs = 0, n_var_vecs = 0;
  int n_gauss() const { return static_cast<int>(gconst.size()); }

  // The Gaussians for likelihoods, evaluated as HTK does, a block of
  // GaussBlocks::kLanes at a time (gauss_blocks.h).
  GaussBlocks gauss_blocks;
  // Fills gauss_blocks from mean, the variances and gconst.
  void build_blocks(const std::vector<float>& variances);
};

// HTK's minimum-duration of a transition matrix (HFB SetMinDurs): the
// fewest emitting states on any path from entry to exit. Returns -1 when
// the exit cannot be reached.
int min_duration(const FlatTrans& t);

}  // namespace ghtk::fb
