#include "hmmdefs/edit/mix_down.h"

#include <cmath>
#include <unordered_set>

#include "hmmdefs/edit/edit_trace.h"
#include "htkio/base/error.h"
#include "htkio/base/log_math.h"
#include "htkio/base/report.h"

namespace ghtk {
namespace {

constexpr int T_MD = 0x10000;  // HTK's trace of every candidate merge

void require_diagonal(const MixtureElem& me) {
  if (me.pdf->ckind != CovKind::Diag) raise(2640, "DownMix: covariance type not supported");
}

// The variance of two components merged (weights normalised), in HTK's
// single-precision order of operations.
inline float merged_var(float w1, float w2, float m1, float m2, float v1, float v2) {
  return w1 * v1 + w2 * v2 + m1 * m1 * (w1 - w1 * w1) + m2 * m2 * (w2 - w2 * w2) - 2 * m1 * m2 * w1 * w2;
}

// HTK's MixMergeCost: the log likelihood change of merging a and b.
float merge_cost(const MixtureElem& a, const MixtureElem& b) {
  const float w1 = a.weight / (a.weight + b.weight), w2 = b.weight / (a.weight + b.weight);
  const std::vector<float>&m1 = a.pdf->mean->v, &m2 = b.pdf->mean->v;
  const std::vector<float>&v1 = a.pdf->var->v, &v2 = b.pdf->var->v;
  float d = 0.0f;
  for (size_t k = 0; k < m1.size(); ++k) {
    const float v = merged_var(w1, w2, m1[k], m2[k], v1[k], v2[k]);
    d += -0.5 * (a.weight * (std::log(TPI * v) - std::log(TPI * v1[k])) +
                 b.weight * (std::log(TPI * v) - std::log(TPI * v2[k])));
  }
  return d;
}

// HTK's MergeMix in place: q is moved to the end, then merged into p
// (the caller drops the last component).
void merge(StreamElem& ste, int p, int q, Reporter& rep) {
  const int last = ste.num_mix() - 1;
  if (q != last) std::swap(ste.mix[q], ste.mix[last]);
  MixtureElem &mep = ste.mix[p], &meq = ste.mix[last];
  const float w1 = mep.weight / (mep.weight + meq.weight), w2 = meq.weight / (mep.weight + meq.weight);
  std::vector<float>&m1 = mep.pdf->mean->v, &v1 = mep.pdf->var->v;
  const std::vector<float>&m2 = meq.pdf->mean->v, &v2 = meq.pdf->var->v;
  float p0 = 0, p1 = 0, p2 = 0;
  for (size_t k = 0; k < m1.size(); ++k) {
    const float v1k = v1[k], v2k = v2[k];
    const float m = w1 * m1[k] + w2 * m2[k];
    const float v = merged_var(w1, w2, m1[k], m2[k], v1k, v2k);
    if (rep.tracing(T_DET)) {
      p0 += -0.5 * (1.0 + std::log(TPI * v));
      p1 += -0.5 * (1.0 + std::log(TPI * v1k));
      p2 += -0.5 * (1.0 + std::log(TPI * v2k));
    }
    m1[k] = m;
    v1[k] = v;
  }
  mep.weight += meq.weight;
  if (rep.tracing(T_DET)) rep.printf("     Likelihood from %.2f,%.2f to %.2f\n", p1, p2, p0);
}

// HTK's DownMixSingle in place: the moment-matched Gaussian of them all.
void down_to_one(StreamElem& ste) {
  std::vector<float>& mean = ste.mix[0].pdf->mean->v;
  const size_t n = mean.size();
  std::vector<float> mt(n, 0.0f), vt(n, 0.0f);
  for (size_t k = 0; k < n; ++k) {
    for (const MixtureElem& me : ste.mix) {
      require_diagonal(me);
      mt[k] += me.weight * me.pdf->mean->v[k];
    }
    for (const MixtureElem& me : ste.mix) {
      const float w = me.weight, mk = me.pdf->mean->v[k];
      vt[k] += w * me.pdf->var->v[k] - w * mk * (mt[k] - mk);
    }
  }
  mean = mt;
  ste.mix[0].pdf->var->v = vt;
  ste.mix[0].weight = 1.0f;
  ste.mix.resize(1);
}

// The cheapest pair (HTK's search, first best kept), with its cost.
float cheapest_pair(const StreamElem& ste, int& p, int& q, float& divergence, Reporter& rep) {
  float bc = static_cast<float>(LZERO);
  const int M = ste.num_mix();
  for (int i = 0; i < M; ++i) {
    require_diagonal(ste.mix[i]);
    for (int j = i + 1; j < M; ++j) {
      const float mc = merge_cost(ste.mix[i], ste.mix[j]);
      if (rep.tracing(T_MD)) {
        rep.printf("Could merge %d (%.2f) with %d (%.2f) for %f\n", i + 1, ste.mix[i].weight, j + 1,
                   ste.mix[j].weight, mc);
        const MixPdf &a = *ste.mix[i].pdf, &b = *ste.mix[j].pdf;
        const int V = a.size();
        for (int k = 0; k < V; ++k) {
          const float x = a.mean->v[k] - b.mean->v[k], va = a.var->v[k], vb = b.var->v[k];
          divergence += x * x / std::sqrt(static_cast<double>(va * vb));
        }
        rep.printf("Divergence %.2f\n", std::sqrt(static_cast<double>(divergence / V)));
      }
      if (mc > bc) p = i, q = j, bc = mc;
    }
  }
  return bc;
}

}  // namespace

int remove_defunct(StreamElem& ste) {
  int M = ste.num_mix(), n = 0;
  for (int m = 0; m < M; ++m)
    if (ste.mix[m].weight <= MINMIX) {
      ste.mix[m] = ste.mix[M - 1];
      --M;
      ++n;
    }
  ste.mix.resize(M);
  return n;
}

void down_mix(StreamElem& ste, const std::string& hname, int max_mix, Reporter& rep) {
  const int old_m = ste.num_mix();
  if (rep.tracing(T_IND)) rep.printf("   Mix Down for %s\n", hname.c_str());
  if (max_mix == 1) down_to_one(ste);
  float divergence = 0.0f;
  while (ste.num_mix() > max_mix) {
    int p = 0, q = 0;
    const float bc = cheapest_pair(ste, p, q, divergence, rep);
    if (rep.tracing(T_DET)) rep.printf("    Merging %d with %d for %f\n", p + 1, q + 1, bc);
    merge(ste, p, q, rep);
    ste.mix.pop_back();
  }
  if (rep.tracing(T_DET) && ste.num_mix() != old_m)
    rep.printf("    %s: mixdown %d -> %d\n", hname.c_str(), old_m, ste.num_mix());
}

void mix_down(const ItemList& streams, int target, Reporter& rep) {
  std::unordered_set<const StreamElem*> done;
  int defunct = 0, defunct_pdfs = 0, totm = 0, totM = 0;
  for (const Item& it : streams.items) {
    StreamElem& ste = it.stream_elem();
    if (!done.insert(&ste).second) continue;
    const std::string& hname = it.hmm->name;
    const int before = ste.num_mix();
    const int n = remove_defunct(ste);
    defunct += n;
    const int M = ste.num_mix();
    if (n > 0) {
      if (rep.tracing(T_DET)) rep.printf("MD %12s : %d out of %d mixes defunct\n", hname.c_str(), n, before);
      ++defunct_pdfs;
    }
    if (target < M) down_mix(ste, hname, target, rep);
    totm += target < M ? target : M;
    totM += M;
  }
  if (rep.tracing(T_BID)) {
    if (defunct > 0) rep.printf("MD: deleted %d defunct mix comps in %d pdfs \n", defunct, defunct_pdfs);
    else rep.print("MD: no defunct mixcomps found \n");
    rep.printf("MD: Number of mixes decreased from %d to %d\n", totM, totm);
  }
}

}  // namespace ghtk
