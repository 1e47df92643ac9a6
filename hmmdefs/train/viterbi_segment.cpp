#include "hmmdefs/train/viterbi_segment.h"

#include "hmmdefs/train/segment_outp.h"
#include "htkio/base/error.h"
#include "htkio/base/strings.h"

namespace ghtk {

ViterbiAligner::ViterbiAligner(const HmmDef& hmm, const std::vector<int>& swidth)
    : hmm_(hmm), swidth_(swidth), offsets_(stream_offsets(swidth)), n_(hmm.num_states),
      last_(n_), cur_(n_) {}

void ViterbiAligner::align(const SegmentStore& store, int seg, Alignment& out) {
  const int T = store.length(seg);
  const int N = n_;
  const TransMat& tr = *hmm_.trans;
  back_.assign(size_t(T) * N, 0);
  // Column 1 from the entry state.
  const float* x = store.frame(seg, 0);
  for (int j = 1; j < N - 1; ++j) {
    const float a = tr.log_prob(0, j);
    last_[j] = a < LSMALL ? float(LZERO) : a + state_logp(hmm_.state(j), swidth_, x);
    back_[j] = 0;
  }
  for (int t = 1; t < T; ++t) {
    x = store.frame(seg, t);
    for (int j = 1; j < N - 1; ++j) {
      int best_i = 1;
      float a = tr.log_prob(1, j);
      float best = a < LSMALL ? float(LZERO) : a + last_[1];
      for (int i = 2; i < N - 1; ++i) {
        a = tr.log_prob(i, j);
        const float p = a < LSMALL ? float(LZERO) : a + last_[i];
        if (p > best) { best = p; best_i = i; }
      }
      cur_[j] = best < LSMALL ? float(LZERO) : best + state_logp(hmm_.state(j), swidth_, x);
      back_[size_t(t) * N + j] = short(best_i);
    }
    std::swap(cur_, last_);
  }
  // Into the exit state.
  int best_i = 1;
  float a = tr.log_prob(1, N - 1);
  float best = a < LSMALL ? float(LZERO) : a + last_[1];
  for (int i = 2; i < N - 1; ++i) {
    a = tr.log_prob(i, N - 1);
    const float p = a < LSMALL ? float(LZERO) : a + last_[i];
    if (p > best) { best = p; best_i = i; }
  }
  if (best < LSMALL) raise(2126, strf("ViterbiAlign: No path found in %d'th segment", seg + 1));
  out.state.resize(T);
  int s = best_i;
  for (int t = T - 1; t >= 0; --t) {
    out.state[t] = s;
    s = back_[size_t(t) * N + s];
  }
  out.log_prob = best;
  // Best Gaussian per frame (weights not considered, as HTK's FindBestMixes).
  const int S = static_cast<int>(swidth_.size());
  out.mix.resize(S);
  for (int st = 0; st < S; ++st) {
    out.mix[st].assign(T, 0);
    for (int t = 0; t < T; ++t) {
      const StreamElem& se = hmm_.state(out.state[t]).streams[st];
      if (se.num_mix() == 1) continue;
      const float* v = store.frame(seg, t) + offsets_[st];
      float best_p = float(LZERO);
      int best_m = -1;
      for (int m = 0; m < se.num_mix(); ++m) {
        const float p = mix_logp(*se.mix[m].pdf, v);
        if (p > best_p) { best_p = p; best_m = m; }
      }
      if (best_m < 0) raise(2125, "FindBestMixes: no best mix");
      out.mix[st][t] = best_m;
    }
  }
}

}  // namespace ghtk
