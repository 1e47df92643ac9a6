#include "hmmdefs/model/tied_discrete.h"

#include <algorithm>
#include <cmath>

#include "hmmdefs/model/likelihood.h"

namespace ghtk {

namespace {
constexpr float kMinDLogP = 0.000001f;  // HTK MINDLOGP
}  // namespace

short dprob_to_short(float p) {
  if (p <= kMinDLogP) return DLOGZERO;
  return static_cast<short>(std::log(static_cast<double>(p)) * DLOGSCALE);
}

double short_to_dprob(short s) {
  if (s == DLOGZERO) return LZERO;
  return std::exp(static_cast<float>(s) / DLOGSCALE);
}

double discrete_log_prob(const StreamElem& se, int symbol, bool discrete_lzero) {
  short ix = se.dprob[symbol - 1];
  if (discrete_lzero && ix == DLOGZERO) return LZERO;
  return static_cast<float>(ix / DLOGSCALE);
}

void precompute_tied(const TiedPool& pool, const float* x, float threshold, int top_m, TiedFrame& out) {
  int n = static_cast<int>(pool.mixes.size());
  std::vector<TiedFrame::Entry>& e = out.top;
  e.resize(n);
  float max_log = static_cast<float>(LZERO);
  for (int m = 0; m < n; ++m) {
    float p = static_cast<float>(gaussian_log_prob(*pool.mixes[m], x));
    max_log = std::max(max_log, p);
    e[m] = {static_cast<short>(m + 1), p};
  }
  out.max_log = max_log;
  // Best first; equal values keep pool order (HTK's qsort leaves their
  // order open, which changes only the order of a sum).
  std::stable_sort(e.begin(), e.end(), [](const auto& a, const auto& b) { return a.prob > b.prob; });
  int kept = top_m > 0 ? std::min(top_m, n) : n;
  if (top_m <= 0) {
    float min_log = max_log - threshold;
    kept = static_cast<int>(std::find_if(e.begin(), e.end(), [&](const auto& t) { return t.prob < min_log; }) -
                            e.begin());
  }
  e.resize(kept);
  for (TiedFrame::Entry& t : e) {
    float p = t.prob - max_log;
    t.prob = p < MINEARG ? 0.0f : static_cast<float>(std::exp(p));
  }
}

double tied_log_prob(const TiedFrame& f, const StreamElem& se) {
  double sum = 0.0;
  for (const TiedFrame::Entry& t : f.top) sum += t.prob * se.mix[t.index - 1].weight;
  return sum >= MINLARG ? static_cast<float>(std::log(sum) + f.max_log) : LZERO;  // HTK's LogFloat
}

}  // namespace ghtk
