#include "hmmdefs/edit/mixture_split.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "hmmdefs/edit/edit_trace.h"
#include "hmmdefs/model/clone.h"
#include "hmmdefs/model/likelihood.h"
#include "htkio/base/error.h"
#include "htkio/base/log_math.h"
#include "htkio/base/report.h"
#include "htkio/base/strings.h"

namespace ghtk {
namespace {

// HTK's SetGCStats: the threshold below which a Gaussian's gConst marks it
// as too sharp to split (mean - 4 standard deviations over the distinct
// Gaussians of the set).
float gconst_threshold(HmmSet& hs, Reporter& rep) {
  fix_all_gconsts(hs);
  double sum = 0, sumsq = 0;
  int count = 0;
  std::unordered_set<const MixPdf*> seen;
  for (const HmmDef* h : hs.physical_hmms())
    for (int i = 1; i + 1 < h->num_states; ++i)
      for (const StreamElem& se : h->states[i]->streams)
        for (const MixtureElem& me : se.mix)
          if (seen.insert(me.pdf.get()).second) {
            const float x = me.pdf->gconst;
            sum += x;
            sumsq += x * x;  // a float product, as in HTK
            ++count;
          }
  const float mean_gc = static_cast<float>(sum / count);
  const float std_gc = static_cast<float>(std::sqrt(sumsq / count - mean_gc * mean_gc));
  if (rep.tracing(T_IND)) rep.printf("  Mean GC = %f, Std Dev GC = %f\n", mean_gc, std_gc);
  return static_cast<float>(mean_gc - 4.0 * std_gc);
}

}  // namespace

void split_gaussian(const MixtureElem& mi, MixtureElem& m1, MixtureElem& m2) {
  m1.pdf = clone_pdf(*mi.pdf);
  m2.pdf = clone_pdf(*mi.pdf);
  m1.weight = m2.weight = static_cast<float>(mi.weight / 2.0);
  const int n = mi.pdf->mean->size();
  for (int k = 0; k < n; ++k) {
    const float x = static_cast<float>(std::sqrt(static_cast<double>(mi.pdf->var->v[k])) *
                                       static_cast<double>(0.2f));
    m1.pdf->mean->v[k] += x;
    m2.pdf->mean->v[k] -= x;
  }
}

namespace {

class MixtureSplitter {
 public:
  MixtureSplitter(float gthresh, SplitCounts& counts, Reporter& rep)
      : gthresh_(gthresh), rep_(rep), counts_(counts), splits_(counts.n) {}

  // Splits every component of a stream afresh.
  void reset(const StreamElem& se) {
    for (const MixtureElem& me : se.mix) splits_[me.pdf.get()] = 0;
  }

  // HTK's HeaviestMix among the first M components.
  int heaviest(const std::string& hname, std::vector<MixtureElem>& me, int M) {
    int maxm = 0;
    float max = 0;
    for (int m = 0; m < M; ++m) {
      const MixPdf* mp = me[m].pdf.get();
      int& hook = splits_[mp];  // HTK keeps this count in the Gaussian's hook
      float w = me[m].weight - hook;
      if (hook < 5000 && mp->gconst < gthresh_) {
        w -= 5000.0f;
        hook = 5000;
        rep_.warning(2637, strf("HeaviestMix: mix %d in %s has v.small gConst [%f]", m + 1,
                                hname.c_str(), mp->gconst));
      }
      if (m == 0 || w > max) max = w, maxm = m;
    }
    if (me[maxm].weight <= MINMIX) raise(2697, "HeaviestMix:  heaviest mix is defunct!");
    if (rep_.tracing(T_DET))
      rep_.printf("               : Split %d (weight=%.3f, count=%d, score=%.3f)\n", maxm + 1,
                  me[maxm].weight, splits_[me[maxm].pdf.get()], max);
    return maxm;
  }

  // HTK's SplitMix: component h becomes two, the second stored at `into`.
  void split(std::vector<MixtureElem>& me, int h, int into) {
    const MixtureElem mi = me[h];
    const int count = splits_[mi.pdf.get()] + 1;
    MixtureElem m1, m2;
    split_gaussian(mi, m1, m2);
    splits_[m1.pdf.get()] = splits_[m2.pdf.get()] = count;
    counts_.kept.push_back(m1.pdf);
    counts_.kept.push_back(m2.pdf);
    me[h] = m1;
    me[into] = m2;
  }

 private:
  float gthresh_;
  Reporter& rep_;
  SplitCounts& counts_;
  std::unordered_map<const MixPdf*, int>& splits_;
};

// HTK's FixDefunctMix: n defunct components are replaced by halves of the
// heaviest ones.
void fix_defunct(MixtureSplitter& sp, const std::string& hname, StreamElem& ste, int n) {
  const int M = ste.num_mix();
  for (int c = 0; c < n; ++c) {
    int l = 0;
    while (l < M && !(ste.mix[l].weight <= MINMIX)) ++l;
    sp.split(ste.mix, sp.heaviest(hname, ste.mix, M), l < M ? l : M - 1);
  }
}

// HTK's UpMix: from M to m components.
void up_mix(MixtureSplitter& sp, const std::string& hname, StreamElem& ste, int m) {
  const int M = ste.num_mix();
  std::vector<MixtureElem> me(ste.mix);
  me.resize(m);
  for (int c = M; c < m; ++c) sp.split(me, sp.heaviest(hname, me, c), c);
  ste.mix = std::move(me);
}

}  // namespace

void up_mix_stream(StreamElem& ste, const std::string& hname, int m, float gthresh,
                   SplitCounts& counts, Reporter& rep) {
  MixtureSplitter sp(gthresh, counts, rep);
  up_mix(sp, hname, ste, m);
}

float mix_up(HmmSet& hs, const ItemList& streams, int target, Reporter& rep) {
  const float gthresh = gconst_threshold(hs, rep);
  SplitCounts counts;
  MixtureSplitter sp(gthresh, counts, rep);
  std::unordered_set<const StreamElem*> done;
  int totm = 0, totM = 0;
  for (const Item& it : streams.items) {
    StreamElem& ste = it.stream_elem();
    if (!done.insert(&ste).second) continue;
    const std::string& hname = it.hmm->name;
    const int M = ste.num_mix();
    sp.reset(ste);
    for (const MixtureElem& me : ste.mix)
      if (me.pdf->ckind != CovKind::Diag && me.pdf->ckind != CovKind::InvDiag)
        raise(2640, "MixUpCommand: only diagonal covariances are supported");
    int defunct = 0;
    for (const MixtureElem& me : ste.mix) defunct += me.weight <= MINMIX ? 1 : 0;
    const int m = target < 0 ? M - target : target;
    int n2fix = 0;
    if (m > M - defunct) {
      n2fix = std::min(m - M + defunct, defunct);
      fix_defunct(sp, hname, ste, n2fix);
    }
    if (rep.tracing(T_IND)) {
      if (n2fix > 0)
        rep.printf("  %12s : mixup %d -> %d (%d defunct restored)\n", hname.c_str(), M, m, n2fix);
      else
        rep.printf("  %12s : mixup %d -> %d\n", hname.c_str(), M, m);
    }
    if (m > M) up_mix(sp, hname, ste, m);
    totm += m;
    totM += M;
  }
  if (rep.tracing(T_BID)) rep.printf(" MU: Number of mixes increased from %d to %d\n", totM, totm);
  return gthresh;
}

}  // namespace ghtk
