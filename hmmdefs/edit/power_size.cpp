#include "hmmdefs/edit/power_size.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <unordered_set>
#include <vector>

#include "hmmdefs/edit/mix_down.h"
#include "htkio/base/log_math.h"
#include "htkio/base/report.h"
#include "htkio/base/strings.h"

namespace ghtk {
namespace {

struct ScannedStream {
  const HmmDef* hmm;
  StreamElem* ste;
  float occ;
};

// HTK's scan over the distinct streams of distinct states.
std::vector<ScannedStream> distinct_streams(HmmSet& hs,
                                            const std::unordered_map<const StateInfo*, float>& occ) {
  std::vector<ScannedStream> out;
  std::unordered_set<const StateInfo*> seen;
  for (HmmDef* h : hs.physical_hmms())
    for (int i = 1; i + 1 < h->num_states; ++i) {
      StateInfo* si = h->states[i].get();
      if (!seen.insert(si).second) continue;
      auto o = occ.find(si);
      for (StreamElem& ste : si->streams) out.push_back({h, &ste, o == occ.end() ? 0.0f : o->second});
    }
  return out;
}

// occ^power as HTK computes it (occupations floored at MINLARG).
double occ_power(float occ, float power) {
  return std::exp(std::log(std::max(static_cast<double>(occ), MINLARG)) * power);
}

// HTK's SetSize: defunct components dropped, then merged or split to tgt.
int set_size(const ScannedStream& s, int tgt, float gthresh, SplitCounts& counts, Reporter& rep) {
  const int n = remove_defunct(*s.ste);
  const int M = s.ste->num_mix();
  if (tgt < M) down_mix(*s.ste, s.hmm->name, tgt, rep);
  else if (tgt > M) up_mix_stream(*s.ste, s.hmm->name, tgt, gthresh, counts, rep);
  return n;
}

// The target of one stream, limited to a step when iterations remain.
int stream_target(float factor, const ScannedStream& s, const PowerSizeArgs& a, int M, int& ideal) {
  const float tgt = factor * occ_power(s.occ, a.power);
  int itgt = static_cast<int>(tgt + 0.5);
  if (itgt < 1) itgt = 1;
  ideal += itgt;
  if (itgt > M && a.its_remaining != 1.0f) {
    const int nummix = M;
    int step = static_cast<int>(
        0.5 + nummix * std::exp(1.0 / a.its_remaining * std::log(itgt / static_cast<float>(nummix))));
    if (step <= nummix) step = nummix + 1;
    itgt = step;
  }
  return itgt;
}

}  // namespace

void power_size(HmmSet& hs, const std::unordered_map<const StateInfo*, float>& occ,
                const PowerSizeArgs& a, float gthresh, SplitCounts& counts, Reporter& rep) {
  rep.printf("Running PowerSize command, tgt #mix/state = %f, power of #frames=%f, NumItsRemaining=%f\n",
             a.avg_num_mix, a.power, a.its_remaining);
  rep.flush();
  std::vector<ScannedStream> streams = distinct_streams(hs, occ);
  float sum = 0, minweight = 1;
  int S = 0, M = 0;
  for (const ScannedStream& s : streams) {
    sum += occ_power(s.occ, a.power);
    ++S;
    M += s.ste->num_mix();
    for (const MixtureElem& me : s.ste->mix) minweight = std::min(me.weight, minweight);
  }
  if (minweight > 0)
    rep.printf("Min weight in this HMM set is %f, perhaps because weights were floored\n"
               "If so, use HERest with -w 0 or no -w option to get unfloored weights.\n",
               minweight);
  const float factor = a.avg_num_mix / (sum / S);
  int new_m = 0, ideal = 0, too_big = 0, defunct = 0;
  for (const ScannedStream& s : streams) {
    const int m = s.ste->num_mix();
    const int itgt = stream_target(factor, s, a, m, ideal);
    new_m += itgt;
    if (itgt > m * 2) ++too_big;
    defunct += set_size(s, itgt, gthresh, counts, rep);
  }
  if (too_big > 0)
    rep.warning(2631, strf("%d(/%d) mixtures are more than doubled in size; you may want to mix up \n"
                           "in multiple iterations as: PS #mix power n, where n = nIts remaining "
                           "(e.g. 3,2,1)",
                           too_big, S));
  rep.printf("Initial %d mixes, final %d mixes, avg %f/state, nDefunct=%d\n", M, new_m,
             new_m / static_cast<float>(S), defunct);
  if (a.its_remaining != 1.0f)
    rep.printf("Aiming for final nMixes = %d, nIts remaining = %f\n", ideal, a.its_remaining - 1.0);
  rep.flush();
}

}  // namespace ghtk
