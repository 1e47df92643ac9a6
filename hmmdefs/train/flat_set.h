// A flat, training-oriented view of an HMM set: what the forward-backward
// pass and the accumulators need, laid out for speed. Sharing (tied
// transition matrices, states, mixture components, mean and variance
// vectors) is kept as shared indices, so statistics of a tied structure
// are pooled in one accumulator block and it is updated once.
#pragma once
#include <cmath>
#include <string>
#include <vector>

#include "hmmdefs/model/stream_gaussians.h"
#include "htkio/base/log_math.h"

namespace ghtk::fb {

constexpr double kNoPrune = 1.0e20;   // "no pruning" beam

struct MixComp {
  int gauss = 0;             // index into FlatSet's Gaussians
  double weight = 1.0;       // linear weight
  double log_weight = 0.0;   // log weight (LZERO when weight is 0)
};

// One stream of a state: its mixture.
struct FlatStream {
  int first_comp = 0, n_comp = 0;  // range in FlatSet::comps
  int acc = 0;                     // accumulator block (occupation, weights)
};

// An emitting state: FlatSet::n_streams() streams from first_stream.
struct FlatState {
  int first_stream = 0;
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

// A distinct mean or covariance vector (matrix, for full covariances).
struct FlatVec {
  int stream = 0;            // 0-based stream
  int width = 0;             // the stream's width
  bool full = false;         // a full covariance: width*(width+1)/2 values
  int size() const { return full ? width * (width + 1) / 2 : width; }
};

struct FlatSet {
  int dim = 0;
  std::vector<int> swidth;       // stream widths (frames are in stream order)
  std::vector<int> soffset;      // first component of each stream in a frame
  int max_mix = 1;           // largest number of components of any stream
  std::vector<FlatModel> models;
  std::vector<FlatTrans> trans;
  std::vector<FlatState> states;
  std::vector<FlatStream> streams;
  std::vector<MixComp> comps;
  // Gaussians (one per distinct mixture component pdf).
  std::vector<int> gauss_stream; // 0-based stream of each Gaussian
  std::vector<int> gauss_mean;   // distinct mean vector of each Gaussian
  std::vector<int> gauss_var;    // distinct covariance of each Gaussian
  std::vector<size_t> gauss_mean_off;  // each Gaussian's mean in `mean`
  std::vector<double> mean;      // the Gaussians' means, contiguous (accumulation)
  std::vector<float> gconst;     // per Gaussian
  std::vector<FlatVec> mean_vecs, var_vecs;
  // The <LOGDET> of the set's input transform (0 without one): HTK adds
  // half of it per frame to the likelihoods it reports (HFB, HERest).
  float input_log_det = 0.0f;
  int n_streams() const { return static_cast<int>(swidth.size()); }
  int n_gauss() const { return static_cast<int>(gauss_mean.size()); }
  const FlatStream& stream(int state, int s) const {
    return streams[states[state].first_stream + s];
  }

  // The Gaussians' log densities, evaluated as HTK does.
  StreamGaussians gaussians;
};

// HTK's minimum-duration of a transition matrix (HFB SetMinDurs): the
// fewest emitting states on any path from entry to exit. Returns -1 when
// the exit cannot be reached.
int min_duration(const FlatTrans& t);

}  // namespace ghtk::fb
